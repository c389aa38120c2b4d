// What the console types out about overruns (console/overrun_notes.hpp): the first at once,
// then at most one note a second with the count since the last and the worst lateness.
#include <catch2/catch.hpp>

#include "console/overrun_notes.hpp"

using arfds::console::OverrunNotes;
using namespace std::chrono_literals;

TEST_CASE("overruns are noted at once, then at most once a second with their count and the worst", "[console]") {
  OverrunNotes notes;
  const auto t0 = OverrunNotes::Clock::time_point{} + 1000s;
  auto first = notes.overrun(t0, 63.6);
  REQUIRE(first);
  CHECK(first->count == 1);
  CHECK(first->late_ms == 63.6);
  CHECK(first->worst_ms == 63.6);
  // A burst of 300 in the next 0.9 s (x200 on a loaded machine): no note ...
  for (int i = 1; i <= 300; ++i) CHECK_FALSE(notes.overrun(t0 + i * 3ms, i == 150 ? 250.0 : 41.0));
  // ... until a second has passed: the one then, and the 300 before it, the worst 250 ms.
  auto second = notes.overrun(t0 + 1000ms, 45.0);
  REQUIRE(second);
  CHECK(second->count == 301);
  CHECK(second->late_ms == 45.0);
  CHECK(second->worst_ms == 250.0);
  // The count and the worst start again after a note.
  CHECK_FALSE(notes.overrun(t0 + 1500ms, 42.0));
  auto third = notes.overrun(t0 + 2000ms, 40.5);
  REQUIRE(third);
  CHECK(third->count == 2);
  CHECK(third->worst_ms == 42.0);
  // RESET: the next overrun is noted at once again.
  notes.reset();
  auto after_reset = notes.overrun(t0 + 2100ms, 50.0);
  REQUIRE(after_reset);
  CHECK(after_reset->count == 1);
}
