// libFuzzer harness: the YAML diagram loader must never crash or hang on any
// input; every rejection is a LoadError. A diagram that loads is also run for
// a few steps (its blocks must not crash on what the loader accepted).
#include <cstddef>
#include <cstdint>
#include <string>

#include "engine/kernel/diagram.hpp"
#include "engine/kernel/simulation.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 1 << 16) return 0;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    auto d = arfds::Diagram::load_string(text, "fuzz.yaml");
    if (d->blocks().size() > 64) return 0;
    arfds::Simulation sim(d);
    sim.start();
    for (int i = 0; i < 3; ++i) sim.step();
  } catch (const arfds::LoadError&) {
  } catch (const arfds::RunError&) {
  }
  return 0;
}
