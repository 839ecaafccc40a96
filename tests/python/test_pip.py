"""pip install into a venv (docs/python.md, "Setting it up"): the package
builds from the source tree with Debian's setuptools and CMake, installs
with its extension, scenarios and fonts, and runs the docs/python.md
walk-through from a folder outside the tree with no PYTHONPATH; `import
mmsim` leaves the environment alone. python3 -m build makes a wheel the
same way. The CMake build is the suite's own (MMSIM_CMAKE_BUILD_DIR), so
nothing is compiled twice."""
import os
import pathlib
import re
import subprocess
import sys
import zipfile

import pytest


def env_for(venv=None):
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "MMSIM_SCENARIO_DIR", "MMSIM_FONT_DIR")}
    build = os.environ.get("MMSIM_BUILD_DIR")
    if not build:
        pytest.fail("MMSIM_BUILD_DIR is not set: run these tests through ctest")
    env.update(MMSIM_CMAKE_BUILD_DIR=build, PIP_NO_INDEX="1", PIP_DISABLE_PIP_VERSION_CHECK="1", MPLBACKEND="Agg")
    if venv:
        env["PATH"] = f"{venv / 'bin'}:{env.get('PATH', '')}"
    return env


def test_pip_install_into_a_venv_runs_the_walk_through(source_dir, tmp_path):
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", str(venv)], check=True)
    r = subprocess.run([str(venv / "bin" / "pip"), "install", "--no-build-isolation", str(source_dir)],
                       capture_output=True, text=True, env=env_for(venv), cwd=tmp_path)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    python = str(venv / "bin" / "python")
    probe = ("import os, mmsim; print(mmsim.__file__); print('MMSIM_SCENARIO_DIR' in os.environ); "
             "s = mmsim.load('prismatic_4'); print(s.source); print(mmsim.run(s, duration=0.1).summary['steps'])")
    work = tmp_path / "work"
    work.mkdir()
    r = subprocess.run([python, "-c", probe], capture_output=True, text=True, env=env_for(venv), cwd=work)
    assert r.returncode == 0, r.stderr
    path, env_set, source, steps = r.stdout.split()
    package = pathlib.Path(path).parent
    assert package.is_relative_to(venv), path
    assert env_set == "False"
    assert source == str(package / "scenarios" / "prismatic_4.toml")
    assert steps == "100"
    assert sorted(p.name for p in (package / "fonts").iterdir()) == ["DejaVuSans.ttf", "DejaVuSansMono.ttf"]

    # The walk-through's blocks, in order, in one namespace, from `work`.
    text = (source_dir / "docs" / "python.md").read_text()
    blocks = re.findall(r"^```python\n(.*?)^```", text, flags=re.S | re.M)
    script = work / "walk_through.py"
    script.write_text("import matplotlib\nmatplotlib.use('Agg')\n" + "\n".join(blocks))
    r = subprocess.run([python, str(script)], capture_output=True, text=True, env=env_for(venv), cwd=work)
    assert r.returncode == 0, r.stderr[-3000:]
    for figure in ("fig8.png", "rho_switch.png", "rho_switch.gif", "e_law.png", "frame.png", "t_converged.png"):
        assert (work / figure).stat().st_size > 1000, figure


def test_build_makes_a_wheel_with_the_extension_and_the_data(source_dir, tmp_path):
    r = subprocess.run([sys.executable, "-m", "build", "--no-isolation", "--wheel", "--outdir", str(tmp_path),
                        str(source_dir)], capture_output=True, text=True, env=env_for(), cwd=tmp_path)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    [wheel] = tmp_path.glob("mmsim-*.whl")
    names = zipfile.ZipFile(wheel).namelist()
    assert any(re.fullmatch(r"mmsim/_core\..*\.so", n) for n in names), names
    assert "mmsim/__init__.py" in names and "mmsim/scenarios/paper_3r.toml" in names
    assert "mmsim/fonts/DejaVuSansMono.ttf" in names
