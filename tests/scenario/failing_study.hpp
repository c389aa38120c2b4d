// A short study of the orbiter with failures of both kinds, shared by the study-report
// tests (tests/scenario/test_montecarlo_report.cpp) and the study page's browser check
// (tests/report/study_browser_check.cpp): 60 s of entry; Cm x 10^8 diverges within a
// second (a failure with its peaks kept; 10^6 tumbles and reaches NaN or not depending
// on rounding); zero weight fails at the start (no metric at all).
#pragma once

#include <string>

namespace arfds::montecarlo_test {

inline std::string failing_study_script() {
  return std::string("local mc = montecarlo\n"
                     "local model = arfds.load('") + ARFDS_SOURCE_DIR + "/models/orbiter/orbiter.yaml')\n"
         "return {\n"
         "  dispersions = {GCNB = mc.normal(1.0, 0.1), ['atmos.density_scale'] = mc.truncated_normal(1, 0.05, 0.9, 1.1),\n"
         "                 WYRG = mc.uniform(-20, 20), PHIDGIC = mc.choice({-15, -10}),\n"
         "                 GCM = mc.choice({1, 1e8}, {4, 1}), WEIGHT = mc.choice({182986, 0}, {5, 1})},\n"
         "  metrics = {final = {'h_ft', 'V_fps'}, peak = {'qbar_psf'}, peak_abs = {'body.beta_deg'},\n"
         "             time_outside = {alpha_hi = {signal = 'body.alpha_deg', max = 34.26}}},\n"
         "  success = {'t_max'},\n"
         "  case = function(c)\n"
         "    local run = model:run{name = c.name, params = c.params}\n"
         "    if c.history then run:record{signals = {'h_ft', 'V_fps', 'body.alpha_deg'}} end\n"
         "    run:report(c.report)\n"
         "    run:stop_when('impact', {signal = 'h_ft', below = 0})\n"
         "    return run:go(60)\n"
         "  end,\n"
         "}\n";
}

}  // namespace arfds::montecarlo_test
