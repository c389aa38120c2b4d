// Minimal blocks for testing the engine alone (the real library is in blocks/).
#pragma once
#include <cmath>

#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/registry.hpp"

namespace arfds::test {

// y = x, dx/dt = f(t, x) for a few known problems.
//   problem 0: dx/dt = -lambda x          (x0 given)
//   problem 1: dx/dt = cos(t)             (x = x0 + sin t)
//   problem 2: dx/dt = u (input)          (pure integrator of an input signal)
class TestOde final : public Block {
 public:
  explicit TestOde(BlockSetup& s)
      : problem_(static_cast<int>(s.constant("problem"))),
        lambda_(s.param("lambda")),
        x0_(s.param("x0")),
        y_(s.output("y")) {
    if (problem_ == 2) u_ = s.input("u", SigType::Real, false);
    s.continuous_states(1);
  }
  void init(Context& c, double) const override { x(c)[0] = param(c, x0_); }
  void output(Context& c) const override { out(c, y_, x(c)[0]); }
  void derivatives(Context& c) const override {
    switch (problem_) {
      case 0: xdot(c)[0] = -param(c, lambda_) * x(c)[0]; break;
      case 1: xdot(c)[0] = std::cos(c.t); break;
      default: xdot(c)[0] = in(c, u_); break;
    }
  }

 private:
  int problem_;
  std::uint32_t lambda_, x0_, y_, u_ = 0;
};

// y = k*u with feedthrough (for loop tests).
class TestGain final : public Block {
 public:
  explicit TestGain(BlockSetup& s) : u_(s.input("u")), y_(s.output("y")), k_(s.param("k")) {}
  void output(Context& c) const override { out(c, y_, param(c, k_) * in(c, u_)); }

 private:
  std::uint32_t u_, y_, k_;
};

// Counts its output() calls and logs the input it saw at major passes; its
// update() copies the major-pass input to `held` (a unit delay).
class TestProbe final : public Block {
 public:
  struct State {
    double calls, last_input, held, updates, last_update_time;
  };
  explicit TestProbe(BlockSetup& s)
      : u_(s.input("u")), calls_(s.output("calls")), seen_(s.output("seen")), held_(s.output("held")),
        updates_(s.output("updates")) {
    s.work<State>();
    s.uses_update();
  }
  void init(Context& c, double) const override { work<State>(c) = State{0, 0, 0, 0, 0}; }
  void output(Context& c) const override {
    auto& st = work<State>(c);
    st.calls += 1;
    st.last_input = in(c, u_);
    out(c, calls_, st.calls);
    out(c, seen_, st.last_input);
    out(c, held_, st.held);
    out(c, updates_, st.updates);
  }
  void update(Context& c) const override {
    auto& st = work<State>(c);
    st.held = st.last_input;
    st.updates += 1;
    st.last_update_time = c.t;
  }

 private:
  std::uint32_t u_, calls_, seen_, held_, updates_;
};

// y = t (the pass's time), a clock.
class TestClock final : public Block {
 public:
  explicit TestClock(BlockSetup& s) : y_(s.output("y")) {}
  void output(Context& c) const override { out(c, y_, c.t); }

 private:
  std::uint32_t y_;
};

}  // namespace arfds::test

namespace arfds::test {
// A boolean source and sink, for type checks.
class TestBoolSource final : public Block {
 public:
  explicit TestBoolSource(BlockSetup& s) : y_(s.output("y", SigType::Bool)) {}
  void output(Context& c) const override { out(c, y_, 1.0); }

 private:
  std::uint32_t y_;
};
class TestBoolSink final : public Block {
 public:
  explicit TestBoolSink(BlockSetup& s) : u_(s.input("u", SigType::Bool)), y_(s.output("y")) {}
  void output(Context& c) const override { out(c, y_, in(c, u_)); }

 private:
  std::uint32_t u_, y_;
};
}  // namespace arfds::test

namespace arfds::test {
// Signals with units, for unit checks: a deg source and a rad sink.
class TestDegSource final : public Block {
 public:
  explicit TestDegSource(BlockSetup& s) : y_(s.output("y", SigType::Real, "deg")) {}
  void output(Context& c) const override { out(c, y_, 10.0); }

 private:
  std::uint32_t y_;
};
class TestRadSink final : public Block {
 public:
  explicit TestRadSink(BlockSetup& s) : u_(s.input_unit("angle_rad", "rad")), y_(s.output("y", SigType::Real, "rad")) {}
  void output(Context& c) const override { out(c, y_, in(c, u_)); }

 private:
  std::uint32_t u_, y_;
};
}  // namespace arfds::test

namespace arfds::test {
// Outputs named like test_gain's input, for '*' wiring: u = 3 t.
class TestUSource final : public Block {
 public:
  explicit TestUSource(BlockSetup& s) : u_(s.output("u")), v_(s.output("v")) {}
  void output(Context& c) const override {
    out(c, u_, 3.0 * c.t);
    out(c, v_, -1.0);
  }

 private:
  std::uint32_t u_, v_;
};
}  // namespace arfds::test

namespace arfds::test {
// A unit delay that reads its input only in sample(): non-feedthrough, so it
// may be ordered before its producer.
class TestDelay final : public Block {
 public:
  struct State {
    double sampled, held;
  };
  explicit TestDelay(BlockSetup& s) : u_(s.input("u", SigType::Real, false)), y_(s.output("y")) {
    s.work<State>();
    s.uses_sample();
  }
  void init(Context& c, double) const override { work<State>(c) = State{0, 0}; }
  void output(Context& c) const override { out(c, y_, work<State>(c).held); }
  void sample(Context& c) const override { work<State>(c).sampled = in(c, u_); }
  void update(Context& c) const override { work<State>(c).held = work<State>(c).sampled; }

 private:
  std::uint32_t u_, y_;
};
}  // namespace arfds::test
