"""Builds the mmsim Python package (pyproject.toml) with CMake: the
extension mmsim._core (the target mmsim_python of python/CMakeLists.txt),
next to the package's Python files, the shipped scenarios
(assets/scenarios) and the two DejaVu fonts the renderer draws with, so an
installed package needs no PYTHONPATH and no system font folder.

The CMake build goes to build-python/cmake, or to $MMSIM_CMAKE_BUILD_DIR
when it names a configured build tree (its module is then built, or found
up to date, there). Everything comes from Debian packages
(scripts/install-deps.sh); nothing is downloaded.
"""
import glob
import os
import shutil
import subprocess
import sys

from setuptools import setup
from setuptools.command.build_py import build_py
from setuptools.dist import Distribution

HERE = os.path.dirname(os.path.abspath(__file__))
FONT_DIR = os.environ.get("MMSIM_FONT_DIR") or "/usr/share/fonts/truetype/dejavu"
FONTS = ("DejaVuSans.ttf", "DejaVuSansMono.ttf")


def cmake_build_dir():
    given = os.environ.get("MMSIM_CMAKE_BUILD_DIR")
    if given and os.path.isfile(os.path.join(given, "CMakeCache.txt")):
        return given, False
    return os.path.join(HERE, "build-python", "cmake"), True


class BuildWithCMake(build_py):
    """build_py, then the extension and the data beside the package."""

    def run(self):
        super().run()
        build, configure = cmake_build_dir()
        if configure:
            subprocess.check_call(["cmake", "-S", HERE, "-B", build, "-DCMAKE_BUILD_TYPE=Release",
                                   f"-DPython_EXECUTABLE={sys.executable}", "-DMMSIM_PYTHON=ON"])
        jobs = str(os.cpu_count() or 1)
        subprocess.check_call(["cmake", "--build", build, "--target", "mmsim_python", "--parallel", jobs])
        package = os.path.join(self.build_lib, "mmsim")
        built = glob.glob(os.path.join(build, "python", "mmsim", "_core*.so"))
        if len(built) != 1:
            raise RuntimeError(f"expected one _core*.so in {build}/python/mmsim, found {built}")
        shutil.copy2(built[0], package)
        scenarios = os.path.join(package, "scenarios")
        os.makedirs(scenarios, exist_ok=True)
        for toml in glob.glob(os.path.join(HERE, "assets", "scenarios", "*.toml")):
            shutil.copy2(toml, scenarios)
        fonts = os.path.join(package, "fonts")
        os.makedirs(fonts, exist_ok=True)
        for font in FONTS:
            path = os.path.join(FONT_DIR, font)
            if not os.path.isfile(path):
                raise RuntimeError(f"{path} is missing: install the Debian package fonts-dejavu-core")
            shutil.copy2(path, fonts)


class BinaryDistribution(Distribution):
    """The package holds a compiled extension: a platform wheel."""

    def has_ext_modules(self):
        return True


setup(
    packages=["mmsim"],
    package_dir={"mmsim": "python/mmsim"},
    cmdclass={"build_py": BuildWithCMake},
    distclass=BinaryDistribution,
    zip_safe=False,
)
