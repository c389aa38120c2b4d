#!/bin/sh
# The full nominal entry (about 1,880 s of flight) at x1 from the page in headless chromium,
# counting overruns (docs/console.md, "Speed"). Takes as long as the entry: not in ctest.
#   bench/console_x1_full_entry.sh ARFDS SOURCE_DIR [RT_PRIORITY]
# RT_PRIORITY (default 10, 0 = none) runs the console server with SCHED_FIFO (chrt -f, as
# root) so that a shared, loaded machine does not take the run thread's deadlines; the
# browser runs at normal priority. Prints console_bench.py's JSON (overruns, late steps,
# load averages at start and end).
set -e
[ $# -ge 2 ] || { echo "usage: $0 ARFDS SOURCE_DIR [RT_PRIORITY]" >&2; exit 2; }
prio=${3:-10}
if [ "$prio" -gt 0 ] && ! chrt -f "$prio" true 2>/dev/null; then
  echo "$0: chrt -f $prio not permitted here; running at normal priority" >&2
  prio=0
fi
exec /usr/bin/python3 "$2/bench/console_bench.py" "$1" "$2" --speed 1 --rt "$prio"
