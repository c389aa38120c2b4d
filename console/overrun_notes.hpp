// What the console types out about overruns (docs/console.md, "Speed"): the first one at
// once, then at most one note a second, which counts those since the last note and gives
// the worst (at x200 on a loaded machine they come by the hundred a second).
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <optional>

namespace arfds::console {

class OverrunNotes {
 public:
  using Clock = std::chrono::steady_clock;
  struct Note {
    double late_ms;        // this overrun's
    std::int64_t count;    // overruns since the last note, this one included
    double worst_ms;       // the most late of them
  };
  // An overrun at `now`, `late_ms` after its deadline: the note to type out, if one is due.
  std::optional<Note> overrun(Clock::time_point now, double late_ms) {
    ++count_;
    worst_ms_ = std::max(worst_ms_, late_ms);
    if (now < next_) return std::nullopt;
    next_ = now + std::chrono::seconds(1);
    const Note n{late_ms, count_, worst_ms_};
    count_ = 0;
    worst_ms_ = 0;
    return n;
  }
  void reset() { *this = OverrunNotes(); }

 private:
  Clock::time_point next_{};
  std::int64_t count_ = 0;
  double worst_ms_ = 0;
};

}  // namespace arfds::console
