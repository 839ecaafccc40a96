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
    env.pop("MMSIM_SCENARIO_DIR", None)
    # prismatic_4 is not compiled in: the installed package must find it
    # under its own prefix's share/mmsim/scenarios, not in the source tree.
    code = ("import mmsim; s = mmsim.load('prismatic_4'); print(mmsim.__file__); "
            "print(mmsim.run(s, duration=0.1).summary['steps']); print(s.source)")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, cwd="/")
    assert r.returncode == 0, r.stderr
    path, steps, source = r.stdout.split()
    prefix = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(path)))))
    assert source == os.path.join(prefix, "share", "mmsim", "scenarios", "prismatic_4.toml"), (source, path)
    return path, steps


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
