#!/bin/bash
# Splits engine/ into engine/kernel (the loaded model and its runs) and engine/host (scenario
# runs, recording, the Lua scenario host, Monte Carlo), mechanically:
#   1. git mv each file of the lists below (an engine/*.cpp|hpp in neither list goes to the
#      host, with a warning: add it to a list and run again if it belongs in the kernel);
#   2. rewrites every mention of a moved path ("engine/simulation.hpp" ->
#      "engine/kernel/simulation.hpp": #include lines, CMake source paths, docs, comments) in
#      every tracked text file;
#   3. replaces the one arfds_engine target by arfds_kernel and arfds_host in the CMake
#      files (Lua linked by the host only, Eigen by the layers that use it).
# Idempotent: run it again after merging branches that still add or include engine/NAME.hpp,
# and it moves and rewrites only what is left. Run from anywhere inside the repository:
#   tools/split_engine.sh            (then: git add -A; git commit)
# The `layering` test (cmake/layering.cmake) then fails on any include from kernel to host.
set -euo pipefail
cd "$(git rev-parse --show-toplevel)"

KERNEL="batch_math.cpp batch_math.hpp block.hpp block_setup.cpp block_setup.hpp build_info.cpp
build_info.hpp compiled_tapes.cpp compiled_tapes.hpp context.hpp diagram.hpp diagram_builder.cpp
diagram_builder.hpp did_you_mean.hpp discrete_state.hpp error.hpp input_cache.cpp input_cache.hpp
input_file.hpp lowered.hpp param_doc.cpp param_doc.hpp params.hpp pass_plan.cpp registry.cpp
registry.hpp signal.hpp simulation.cpp simulation.hpp units.cpp units.hpp yaml_cache.cpp
yaml_cache.hpp yaml_util.hpp load_warnings.cpp load_warnings.hpp live_param.cpp format_double.cpp format_double.hpp"
HOST="lua_sandbox.cpp lua_sandbox.hpp lua_scenario.cpp lua_scenario.hpp recorder.cpp recorder.hpp
scenario_dot.cpp scenario_dot.hpp scenario_host.cpp scenario_host.hpp scenario_run.cpp
scenario_run.hpp"
# engine/montecarlo/ goes to engine/host/montecarlo/, except its random number generator,
# which blocks/noise.cpp uses too: engine/kernel/random.hpp.

moves=()   # "old new" pairs, paths relative to the repository
add_move() { moves+=("$1 $2"); }
for f in $KERNEL; do add_move "engine/$f" "engine/kernel/$f"; done
for f in $HOST; do add_move "engine/$f" "engine/host/$f"; done
add_move engine/montecarlo/random.hpp engine/kernel/random.hpp
for f in $(git ls-files 'engine/montecarlo/*' | sed 's|^engine/montecarlo/||'); do
  [ "$f" = random.hpp ] || add_move "engine/montecarlo/$f" "engine/host/montecarlo/$f"
done
for f in $(git ls-files 'engine/*.cpp' 'engine/*.hpp' | grep -E '^engine/[^/]+$' || true); do
  b=${f#engine/}
  if ! printf '%s\n' $KERNEL $HOST | grep -qx "$b"; then
    echo "split_engine: warning: $f is in neither list; moved to engine/host/" >&2
    add_move "$f" "engine/host/$b"
  fi
done

# 1. Moves.
mkdir -p engine/kernel engine/host
for m in "${moves[@]}"; do
  set -- $m
  if [ -e "$1" ] && git ls-files --error-unmatch "$1" >/dev/null 2>&1; then
    if [ -e "$2" ]; then echo "split_engine: both $1 and $2 exist; resolve by hand" >&2; exit 1; fi
    mkdir -p "$(dirname "$2")"
    git mv "$1" "$2"
  fi
done
rmdir engine/montecarlo 2>/dev/null || true

# 2. Rewrite the paths in every tracked text file (this script excepted).
map_file=$(mktemp)
trap 'rm -f "$map_file"' EXIT
for m in "${moves[@]}"; do echo "$m" >> "$map_file"; done
git ls-files -z -- '*.cpp' '*.hpp' '*.h' '*.cmake' '*CMakeLists.txt' '*.md' '*.py' '*.lua' '*.sh' \
    '*.yaml' '*.json' '*.txt' '*.in' |
  MAP="$map_file" /usr/bin/python3 -c '
import os, re, sys
pairs = [l.split() for l in open(os.environ["MAP"]) if l.strip()]
pairs.sort(key=lambda p: -len(p[0]))
alt = "|".join(re.escape(o) for o, _ in pairs)
new_of = dict(pairs)
# Not inside another name: not after a letter, digit, ".", "-", or a "/" that follows one
# (so "${CMAKE_CURRENT_SOURCE_DIR}/engine/x.cpp" is rewritten, "foo/engine/x.cpp" is not).
path_re = re.compile(r"(?<![\w.-])(?<![\w.-]/)(" + alt + r")(?![\w])")
dir_re = re.compile(r"(?<![\w.-])(?<![\w.-]/)engine/montecarlo(?=/|\b)")
me = "tools/split_engine.sh"
for name in sys.stdin.buffer.read().split(b"\0"):
    name = name.decode()
    if not name or name == me or not os.path.isfile(name):
        continue
    try:
        text = open(name, encoding="utf-8").read()
    except UnicodeDecodeError:
        continue
    out = path_re.sub(lambda m: new_of[m.group(1)], text)
    out = dir_re.sub("engine/host/montecarlo", out)
    if out != text:
        open(name, "w", encoding="utf-8").write(out)
'

# 3. CMake targets: arfds_engine becomes arfds_kernel (yaml-cpp, threads, libmvec) and
# arfds_host (Lua). The blocks and linear layers use the kernel only, with Eigen.
/usr/bin/python3 - <<'PY'
import re, subprocess
files = [f for f in subprocess.run(["git", "ls-files", "CMakeLists.txt", "cmake/*.cmake"],
                                   capture_output=True, text=True, check=True).stdout.split()]
old_def = re.compile(
    r"arfds_library\(arfds_engine engine\)\n"
    r"target_link_libraries\(arfds_engine PUBLIC yaml-cpp Eigen3::Eigen PkgConfig::LUA Threads::Threads\)\n"
    r"target_compile_definitions\(arfds_engine PUBLIC ARFDS_VERSION=\"\$\{PROJECT_VERSION\}\"\)\n")
new_def = (
    "# engine/kernel: the loaded model and its runs; engine/host: scenario runs, recording, the Lua\n"
    "# scenario host, Monte Carlo. No kernel file includes a host file (the `layering` test).\n"
    "arfds_library(arfds_kernel engine/kernel)\n"
    "target_link_libraries(arfds_kernel PUBLIC yaml-cpp Threads::Threads)\n"
    "target_compile_definitions(arfds_kernel PUBLIC ARFDS_VERSION=\"${PROJECT_VERSION}\")\n"
    "arfds_library(arfds_host engine/host)\n"
    "target_link_libraries(arfds_host PUBLIC arfds_kernel PkgConfig::LUA)\n")
for f in files:
    s = open(f).read()
    t = old_def.sub(lambda m: new_def, s)
    t = t.replace("target_link_libraries(arfds_engine PUBLIC ${ARFDS_LIBMVEC})",
                  "target_link_libraries(arfds_kernel PUBLIC ${ARFDS_LIBMVEC})")
    t = t.replace("target_compile_definitions(arfds_engine PUBLIC ARFDS_HAVE_LIBMVEC=1)",
                  "target_compile_definitions(arfds_kernel PUBLIC ARFDS_HAVE_LIBMVEC=1)")
    t = t.replace("target_link_libraries(arfds_blocks PUBLIC arfds_engine PkgConfig::MUPARSER)",
                  "target_link_libraries(arfds_blocks PUBLIC arfds_kernel Eigen3::Eigen PkgConfig::MUPARSER)")
    t = t.replace("target_link_libraries(arfds_linear PUBLIC arfds_engine)",
                  "target_link_libraries(arfds_linear PUBLIC arfds_kernel Eigen3::Eigen)")
    # Every other use links both layers' objects (programs, tools, fuzz harnesses).
    t = re.sub(r"(?<![\w-])arfds_engine(?![\w-])", "arfds_kernel arfds_host", t)
    if t != s:
        open(f, "w").write(t)
PY
echo "split_engine: done ($(git status --porcelain | wc -l) paths changed)"
