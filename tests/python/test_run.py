"""mmsim.run against mmsim-headless run: the same trace, value for value as
the CSV prints them, and the same JSON summary."""
import json

import numpy as np
import pytest

import mmsim
from conftest import digits10

# Every shipped scenario: one robot and cooperative, set-points and paths,
# limits, props and walls, and a [push] task.
SCENARIOS = ["paper_3r", "path_circle", "path_figure8", "linear_limits", "obstacle_push", "props_walls", "pr_arm",
             "prismatic_4", "dual_arm", "coop_bar", "coop_triangle"]


def cli_run(cli, tmp_path, name, *args):
    trace = tmp_path / "trace.csv"
    r = cli("run", name, "--trace", trace, "--summary", "json", *args, ok=(0, 4))
    lines = trace.read_text().splitlines()
    return lines[0].split(","), lines[1:], json.loads(r.stdout)


def row_text(row):
    return ",".join(v if isinstance(v, str) else digits10(v) for v in row.tolist())


def without_wall_time(summary):
    return {k: v for k, v in summary.items() if k != "wall_s"}


@pytest.mark.parametrize("name", SCENARIOS)
def test_trace_and_summary_equal_the_cli(cli, tmp_path, name):
    columns, lines, summary = cli_run(cli, tmp_path, name, "--duration", "3", "--trace-every", "7")
    result = mmsim.run(mmsim.load(name), duration=3, trace_every=7)
    assert result.columns == columns
    assert len(result.trace) == len(lines)
    for i, (row, line) in enumerate(zip(result.trace, lines)):
        assert row_text(row) == line, f"row {i}"
    assert without_wall_time(result.summary) == without_wall_time(summary)


def test_whole_default_run_equals_the_cli(cli, tmp_path):
    columns, lines, summary = cli_run(cli, tmp_path, "paper_3r")
    result = mmsim.run(mmsim.load("paper_3r"))
    assert result.summary["converged"] is True
    assert [row_text(r) for r in result.trace] == lines
    assert without_wall_time(result.summary) == without_wall_time(summary)


def test_set_overrides_equal_the_cli(cli, tmp_path):
    columns, lines, summary = cli_run(cli, tmp_path, "paper_3r", "--set", "controller.rho_switch=3.5", "--set",
                                      "controller.k_e=2", "--duration", "6", "--trace-every", "50")
    scenario = mmsim.load("paper_3r", set={"controller.rho_switch": 3.5})
    scenario.controller.k_e = 2
    result = mmsim.run(scenario, duration=6, trace_every=50)
    assert [row_text(r) for r in result.trace] == lines
    assert without_wall_time(result.summary) == without_wall_time(summary)


def test_trace_is_a_structured_array_with_mode_letters():
    result = mmsim.run(mmsim.load("paper_3r"), duration=1)
    trace = result.trace
    assert trace.dtype["t"] == np.float64 and trace.dtype["mode"] == np.dtype("<U1")
    assert set(np.unique(trace["mode"])) <= {"e", "m", "p", "t"}
    assert trace["t"][0] == 0.0 and trace["t"][-1] == pytest.approx(1.0)
    assert len(trace) == 1001
    assert result.summary["steps"] == 1000


def test_to_pandas_has_the_trace_columns():
    pandas = pytest.importorskip("pandas")
    result = mmsim.run(mmsim.load("paper_3r"), duration=0.5, trace_every=10)
    frame = result.to_pandas()
    assert isinstance(frame, pandas.DataFrame)
    assert list(frame.columns) == result.columns
    assert np.array_equal(frame["jpinv"].to_numpy(), result.trace["jpinv"])


def test_run_without_trace_has_the_same_summary():
    scenario = mmsim.load("paper_3r")
    a = mmsim.run(scenario, duration=4)
    b = mmsim.run(scenario, duration=4, trace=False)
    assert b.trace is None
    assert without_wall_time(a.summary) == without_wall_time(b.summary)
