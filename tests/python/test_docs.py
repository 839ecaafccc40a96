"""docs/python.md's walk-through: its python code blocks run, in order, in
one namespace, with matplotlib's Agg backend, in a temporary directory."""
import os
import re

import pytest


def blocks(source_dir):
    text = (source_dir / "docs" / "python.md").read_text()
    return re.findall(r"^```python\n(.*?)^```", text, flags=re.S | re.M)


def test_walk_through_runs_and_writes_its_figures(source_dir, tmp_path, monkeypatch):
    pytest.importorskip("matplotlib")
    import matplotlib
    matplotlib.use("Agg")
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("MPLCONFIGDIR", str(tmp_path / "mpl"))
    code = blocks(source_dir)
    assert len(code) >= 6
    namespace = {"__name__": "walk_through"}
    for i, block in enumerate(code):
        exec(compile(block, f"docs/python.md block {i + 1}", "exec"), namespace)
    for figure in ("fig8.png", "fig8_own.png", "rho_switch.png", "rho_switch.gif", "e_law.png", "frame.png", "t_converged.png"):
        assert (tmp_path / figure).stat().st_size > 1000, figure
    assert namespace["result"].summary["converged"] is True
    assert namespace["tight"].controller.rho_switch == 3.5
    assert namespace["sim"].summary["guarantees_kept"] is True
    assert len(namespace["converged"]) > 0
