"""Builds the extension arfds._arfds with the project's CMake build (the target arfds_python
of the repository's CMakeLists.txt) and packages it with python/arfds.

Environment: ARFDS_PIP_BUILD_DIR, the CMake build folder (default <repository>/build-pip);
ARFDS_CMAKE_ARGS, more arguments for the CMake configure step; ARFDS_BUILD_JOBS, parallel jobs
(default 2). ccache is used when it is installed. ARFDS_PIP_PREBUILT=<path to _arfds*.so>
packages a module built already (by the project's build) and runs no CMake: the test
python/tests/test_pip.py does that.
"""
import glob
import os
import re
import shlex
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
BUILD = os.path.abspath(os.environ.get("ARFDS_PIP_BUILD_DIR") or os.path.join(ROOT, "build-pip"))


def project_version():
    with open(os.path.join(ROOT, "CMakeLists.txt")) as f:
        m = re.search(r"project\(\s*arfds\s+VERSION\s+([0-9.]+)", f.read())
    if not m:
        sys.exit("setup.py: no `project(arfds VERSION x.y.z)` in " + os.path.join(ROOT, "CMakeLists.txt"))
    return m.group(1)


class CMakeBuild(build_ext):
    """The extension comes out of CMake: configure, build the one target, copy the module."""

    def build_extension(self, ext):
        dest = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(dest), exist_ok=True)
        prebuilt = os.environ.get("ARFDS_PIP_PREBUILT")
        if prebuilt:
            if os.path.basename(dest) != os.path.basename(prebuilt):
                sys.exit("setup.py: ARFDS_PIP_PREBUILT is " + prebuilt + ", not a module for this Python (" +
                         os.path.basename(dest) + ")")
            shutil.copyfile(prebuilt, dest)
            return
        cmake = shutil.which("cmake")
        if not cmake:
            sys.exit("setup.py: cmake not found (Debian: apt-get install cmake)")
        args = [cmake, "-S", ROOT, "-B", BUILD, "-DCMAKE_BUILD_TYPE=Release", "-DARFDS_LTO=OFF",
                "-DARFDS_BENCH=OFF", "-DARFDS_PYTHON=ON", "-DPython3_EXECUTABLE=" + sys.executable]
        if shutil.which("ccache"):
            args.append("-DCMAKE_CXX_COMPILER_LAUNCHER=ccache")
        args += shlex.split(os.environ.get("ARFDS_CMAKE_ARGS", ""))
        jobs = os.environ.get("ARFDS_BUILD_JOBS", "2")
        subprocess.check_call(args)
        subprocess.check_call([cmake, "--build", BUILD, "--target", "arfds_python", "-j", jobs])
        built = glob.glob(os.path.join(BUILD, "python", "arfds", "_arfds*.so"))
        if len(built) != 1:
            sys.exit("setup.py: expected one _arfds*.so in " + os.path.join(BUILD, "python", "arfds") +
                     ", found " + str(built))
        shutil.copyfile(built[0], dest)


os.makedirs(BUILD, exist_ok=True)

setup(
    version=project_version(),
    packages=["arfds"],
    package_dir={"arfds": os.path.join("arfds")},
    ext_modules=[Extension("arfds._arfds", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    # setuptools' own scratch folders beside the CMake build, not in the source tree.
    options={"build": {"build_base": os.path.join(BUILD, "setuptools")},
             "egg_info": {"egg_base": BUILD}},
    zip_safe=False,
)
