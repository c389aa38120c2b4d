#include "test_blocks_fixture.hpp"

namespace arfds::test {
ARFDS_REGISTER_BLOCK(TestOde, "test_ode", "known ODEs for integrator tests", (std::vector<ParamDoc>{pd::integer("problem", "-", "which ODE", 0), pd::run("lambda", "1/s", "decay rate", 1.0), pd::run("x0", "-", "initial value", 1.0)}), {}, {"y"})
ARFDS_REGISTER_BLOCK(TestGain, "test_gain", "y = k u", (std::vector<ParamDoc>{pd::run("k", "-", "gain", 1.0)}), {"u"}, {"y"})
ARFDS_REGISTER_BLOCK(TestProbe, "test_probe", "rate probe", {}, {"u"}, (std::vector<std::string>{"calls", "seen", "held", "updates"}))
ARFDS_REGISTER_BLOCK(TestClock, "test_clock", "y = t", {}, {}, {"y"})
}  // namespace arfds::test
namespace arfds::test {
ARFDS_REGISTER_BLOCK(TestBoolSource, "test_bool_source", "y = true", {}, {}, {"y"})
ARFDS_REGISTER_BLOCK(TestBoolSink, "test_bool_sink", "y = u", {}, {"u"}, {"y"})
}  // namespace arfds::test
namespace arfds::test {
ARFDS_REGISTER_BLOCK(TestDegSource, "test_deg_source", "y = 10 deg", {}, {}, {"y"})
ARFDS_REGISTER_BLOCK(TestRadSink, "test_rad_sink", "y = u (rad)", {}, {"angle_rad"}, {"y"})
}  // namespace arfds::test
namespace arfds::test {
ARFDS_REGISTER_BLOCK(TestUSource, "test_u_source", "u = 3t, v = -1", {}, {}, (std::vector<std::string>{"u", "v"}))
}  // namespace arfds::test
namespace arfds::test {
ARFDS_REGISTER_BLOCK(TestDelay, "test_delay", "y = u of the previous step (sampled at the end of the major pass)", {}, {"u"}, {"y"})
}  // namespace arfds::test
