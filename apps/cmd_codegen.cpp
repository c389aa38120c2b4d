// `arfds codegen DIAGRAM.yaml --out FILE.cpp`: a diagram's compiled tapes (docs/architecture.md,
// "Compiled pass plans"; engine/kernel/compiled_tapes.hpp).
#include <getopt.h>

#include <cstdlib>
#include <iostream>
#include <string>

#include "apps/commands.hpp"
#include "engine/kernel/compiled_tapes.hpp"
#include "engine/kernel/diagram.hpp"
#include "engine/kernel/error.hpp"
#include "engine/host/recorder.hpp"
#include "engine/kernel/simulation.hpp"

namespace {

const char* kCodegenHelp =
    "usage: arfds codegen DIAGRAM.yaml --out FILE.cpp [--steps-per-second N]\n"
    "\n"
    "Plan a run of the diagram with its default parameters (as `arfds check` does) and\n"
    "write its tapes -- the runs of lowered blocks (sums, gains, limiters, compares,\n"
    "logic, trig...: engine/kernel/lowered.hpp) that each pass evaluates as one entry -- as\n"
    "straight-line C++. Built into arfds, a run whose tape has exactly these operations\n"
    "runs the compiled code; any other tape is interpreted, with the same results. The\n"
    "build generates the orbiter's file itself (cmake/codegen.cmake, arfds_codegen).\n"
    "\n"
    "  -o, --out FILE            the C++ file to write (replaced)\n"
    "  -n, --steps-per-second N  integration steps per second of the planned run (default 25)\n"
    "  -h, --help                this text\n";

int cmd_codegen(int argc, char** argv) {
  static const option longopts[] = {{"out", required_argument, nullptr, 'o'},
                                    {"steps-per-second", required_argument, nullptr, 'n'},
                                    {"help", no_argument, nullptr, 'h'},
                                    {nullptr, 0, nullptr, 0}};
  std::string out;
  double steps_per_second = 25.0;
  optind = 0;
  opterr = 0;
  for (int c; (c = getopt_long(argc, argv, "o:n:h", longopts, nullptr)) != -1;) {
    switch (c) {
      case 'o': out = optarg; break;
      case 'n': {
        char* end = nullptr;
        steps_per_second = std::strtod(optarg, &end);
        if (end == optarg || *end != '\0' || !(steps_per_second > 0.0)) {
          std::cerr << "arfds: codegen: --steps-per-second needs a positive number, not '" << optarg
                    << "'\n\n" << kCodegenHelp;
          return 2;
        }
        break;
      }
      case 'h': std::cout << kCodegenHelp; return 0;
      default:
        std::cerr << "arfds: codegen: unknown or incomplete option '" << argv[optind - 1] << "'\n\n"
                  << kCodegenHelp;
        return 2;
    }
  }
  if (optind != argc - 1 || out.empty()) {
    std::cerr << "arfds: codegen: give one diagram file and --out FILE\n\n" << kCodegenHelp;
    return 2;
  }
  const std::string diagram = argv[optind];
  if (arfds::app::replaces_input(out, diagram)) {
    std::cerr << "arfds: codegen: --out " << out << " is the diagram itself\n";
    return 2;
  }
  try {
    arfds::Simulation sim(arfds::Diagram::load(diagram));
    sim.options().steps_per_second = steps_per_second;
    sim.start();
    arfds::AtomicFile f(out);
    f.write(arfds::compiled_tapes_source(sim.tape_ops(), diagram));
    f.commit();
  } catch (const arfds::LoadError& e) {
    std::cerr << e.what() << "\n";
    return 3;
  } catch (const arfds::RunError& e) {
    std::cerr << "arfds: codegen: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

const arfds::app::CommandRegistrar reg{"codegen", "write a diagram's compiled tapes as C++ (arfds codegen --help)",
                                       &cmd_codegen};

}  // namespace
