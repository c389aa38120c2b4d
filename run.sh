#!/usr/bin/env bash
# One entry point for a fresh Debian 12 machine:
#   ./run.sh nominal   install what is needed, build, fly the nominal entry (outputs in runs/nominal)
#   ./run.sh test      install what is needed, build, run every test
#   ./run.sh sanitize  the same tests built with ASan + UBSan, and the threaded ones with TSan
#                      (CI runs it after `test`)
# Set ARFDS_NO_INSTALL=1 to skip the apt-get step (packages already there), ARFDS_PGO=1 for
# the profile-guided build (below).
set -euo pipefail
cd "$(dirname "$0")"

# What `./run.sh nominal` needs: the compiler, the libraries arfds links, the report's
# charting script, gnuplot and graphviz for the README's image and diagram examples, and
# Open MPI (arfds is built with it when it is there, so every build gets the same program).
packages=(build-essential cmake pkg-config libeigen3-dev libyaml-cpp-dev liblua5.4-dev catch2
          libmuparser-dev graphviz python3 libjs-dygraphs gnuplot-nox
          openmpi-bin libopenmpi-dev libpugixml-dev libcpp-httplib-dev nlohmann-json3-dev)
# What only the tests and the Python module need (`test`, `sanitize`): benchmarks, headless
# chromium for the page tests, the module's build and test tools, the pip install's test.
test_packages=(libbenchmark-dev chromium python3-websocket python3-dev pybind11-dev python3-numpy
               python3-pandas python3-pytest python3-matplotlib python3-yaml python3-jsonschema
               python3-pip python3-setuptools python3-wheel python3-venv)

# install_packages [test]: the first result's packages, and with `test` the tests' too.
install_packages() {
  [ "${ARFDS_NO_INSTALL:-0}" = 1 ] && return 0
  local missing=() wanted=("${packages[@]}")
  [ "${1:-}" = test ] && wanted+=("${test_packages[@]}")
  for p in "${wanted[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  echo "installing: ${missing[*]}"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}"
}

build() {
  local dir=$1; shift
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
  cmake --build "$dir" -j"$(nproc)" ${ARFDS_TARGETS:+--target $ARFDS_TARGETS}
}

# The Release build in build/: plain optimised by default (the first result soonest).
# ARFDS_PGO=1 optimises it with a profile of the nominal entry instead (GCC profile-guided
# optimisation, docs/architecture.md "Profile-guided build"): an instrumented arfds in
# build-pgo flies the nominal once, then build/ is compiled with its counts. The same results
# bit for bit, 7-10 % faster, one more build. `./build/arfds --version` says which it is.
build_release() {
  if [ "${ARFDS_PGO:-0}" != 1 ]; then
    build build -DARFDS_PGO_USE= -DARFDS_PGO_GENERATE=
  else
    local profile="$PWD/build-pgo/profile"
    cmake -S . -B build-pgo -DCMAKE_BUILD_TYPE=Release -DARFDS_BENCH=OFF -DARFDS_PGO_GENERATE="$profile" >/dev/null
    echo "profile-guided build: instrumented arfds in build-pgo, then the training run"
    cmake --build build-pgo -j"$(nproc)" --target arfds
    rm -rf "$profile" build-pgo/training
    ./build-pgo/arfds run scenarios/nominal_entry.lua --out build-pgo/training --quiet
    build build -DARFDS_PGO_USE="$profile"
  fi
  ./build/arfds --version
}

case "${1:-}" in
  nominal)
    install_packages
    ARFDS_TARGETS=arfds build_release   # only the program: the tests come with `test`
    mkdir -p runs
    ./build/arfds run scenarios/nominal_entry.lua --out runs/nominal
    ;;
  test)
    install_packages test
    build_release
    (cd build && ctest --output-on-failure -j"$(nproc)")
    ;;
  sanitize)
    # The whole suite again under AddressSanitizer and UndefinedBehaviorSanitizer (line
    # tables only, -g1: the reports' stacks keep file:line), then the threaded tests under
    # ThreadSanitizer (cmake/tsan.cmake: only test_tsan is built in build-tsan).
    install_packages test
    build build-asan -DARFDS_SANITIZE=ON -DARFDS_BENCH=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo \
          -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG"
    (cd build-asan && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
       ctest --output-on-failure -j"$(nproc)")
    ARFDS_TARGETS=test_tsan build build-tsan -DARFDS_TSAN=ON -DARFDS_BENCH=OFF -DARFDS_PYTHON=OFF \
          -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG"
    (cd build-tsan && ctest --output-on-failure -R '^tsan$')
    ;;
  *)
    echo "usage: ./run.sh nominal | test | sanitize" >&2
    exit 2
    ;;
esac
