"""cmake --install puts the package where Debian's python3 finds it: for
prefix /usr in lib/python3/dist-packages, for another prefix in
lib/python3.N/dist-packages (python/CMakeLists.txt)."""
import os
import pathlib
import subprocess
import sys

import pytest


def install(tmp_path, prefix, destdir=None):
    env = dict(os.environ)
    if destdir:
        env["DESTDIR"] = str(destdir)
    build = os.environ.get("MMSIM_BUILD_DIR")
    if not build:
        pytest.fail("MMSIM_BUILD_DIR is not set: run these tests through ctest")
    subprocess.run(["cmake", "--install", build, "--prefix", str(prefix)], check=True, env=env, capture_output=True)


def imports_from(site):
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(site)
    code = "import mmsim; print(mmsim.__file__); print(mmsim.run(mmsim.load('paper_3r'), duration=0.1).summary['steps'])"
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, cwd="/")
    assert r.returncode == 0, r.stderr
    return r.stdout.split()


def test_prefix_usr_goes_to_dist_packages(tmp_path):
    install(tmp_path, "/usr", destdir=tmp_path)
    site = tmp_path / "usr/lib/python3/dist-packages"
    assert (site / "mmsim/__init__.py").is_file()
    assert list((site / "mmsim").glob("_core*.so"))
    path, steps = imports_from(site)
    assert path.startswith(str(site)) and steps == "100"


def test_another_prefix_gets_the_versioned_path(tmp_path):
    prefix = tmp_path / "opt"
    install(tmp_path, prefix)
    site = prefix / f"lib/python{sys.version_info.major}.{sys.version_info.minor}/dist-packages"
    assert (site / "mmsim/__init__.py").is_file()
    path, steps = imports_from(site)
    assert path.startswith(str(site)) and steps == "100"
