// Catch2's main, first saying which build is under test (ctest keeps it in its log).
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include <cstdio>

#include "engine/kernel/build_info.hpp"

int main(int argc, char* argv[]) {
  std::fprintf(stderr, "arfds build under test: %s\n", arfds::build_kind());
  return Catch::Session().run(argc, argv);
}
