// arfds_codegen DIAGRAM.yaml --out FILE.cpp [--steps-per-second N]: the build's code
// generator for compiled tapes (cmake/codegen.cmake writes the orbiter's at build time).
// It links the engine and the block layers but no generated file, so it can always be
// built, whatever the opcodes or the diagrams became; it plans and writes what
// `arfds codegen` does (engine/kernel/compiled_tapes.hpp).
#include <cstdlib>
#include <iostream>
#include <string>

#include "engine/kernel/compiled_tapes.hpp"
#include "engine/kernel/diagram.hpp"
#include "engine/kernel/error.hpp"
#include "engine/host/recorder.hpp"
#include "engine/kernel/simulation.hpp"

int main(int argc, char** argv) {
  std::string diagram, out;
  double steps_per_second = 25.0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc) {
      out = argv[++i];
    } else if (a == "--steps-per-second" && i + 1 < argc) {
      char* end = nullptr;
      steps_per_second = std::strtod(argv[++i], &end);
      if (*end != '\0' || !(steps_per_second > 0.0)) {
        std::cerr << "arfds_codegen: --steps-per-second needs a positive number\n";
        return 2;
      }
    } else if (diagram.empty() && !a.empty() && a[0] != '-') {
      diagram = a;
    } else {
      std::cerr << "usage: arfds_codegen DIAGRAM.yaml --out FILE.cpp [--steps-per-second N]\n";
      return 2;
    }
  }
  if (diagram.empty() || out.empty()) {
    std::cerr << "usage: arfds_codegen DIAGRAM.yaml --out FILE.cpp [--steps-per-second N]\n";
    return 2;
  }
  try {
    arfds::Simulation sim(arfds::Diagram::load(diagram));
    sim.options().steps_per_second = steps_per_second;
    sim.start();
    arfds::AtomicFile f(out);
    f.write(arfds::compiled_tapes_source(sim.tape_ops(), diagram));
    f.commit();
  } catch (const std::exception& e) {
    std::cerr << "arfds_codegen: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
