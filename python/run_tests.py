"""ctest's `python` test: pytest over python/tests with the built package on PYTHONPATH.

In a sanitizer build (--sanitize ON) the module is instrumented and Debian's python3 is
not: the ASan and UBSan runtimes are preloaded (LD_PRELOAD, by re-executing this script)
so that the module can load, with leak detection off (the interpreter keeps allocations at
exit by design, which LeakSanitizer would report). Exit 77 (ctest: skipped) when the
runtimes cannot be found.
"""
import argparse
import os
import subprocess
import sys

ap = argparse.ArgumentParser()
ap.add_argument("--pypath", required=True)
ap.add_argument("--tests", required=True)
ap.add_argument("--arfds", required=True)
ap.add_argument("--src", required=True)
ap.add_argument("--work", required=True)
ap.add_argument("--sanitize", default="OFF")
ap.add_argument("--cxx", default="c++")
a = ap.parse_args()

env = dict(os.environ, PYTHONPATH=a.pypath, ARFDS_BINARY=a.arfds, ARFDS_SOURCE_DIR=a.src,
           ARFDS_TEST_WORK=a.work)
if a.sanitize.upper() in ("ON", "1", "TRUE", "YES"):
    libs = []
    for name in ("libasan.so", "libubsan.so"):
        p = subprocess.run([a.cxx, "-print-file-name=" + name], capture_output=True, text=True).stdout.strip()
        if not os.path.isabs(p) or not os.path.exists(p):
            print(f"SKIP: sanitizer build, and no {name} to preload into {sys.executable}")
            sys.exit(77)
        libs.append(p)
    env.update(LD_PRELOAD=" ".join(libs), ASAN_OPTIONS="detect_leaks=0:abort_on_error=1",
               UBSAN_OPTIONS="print_stacktrace=1", ARFDS_SANITIZED="1")
os.makedirs(a.work, exist_ok=True)
rc = subprocess.call([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", a.tests],
                     cwd=a.work, env=env)
sys.exit(rc)
