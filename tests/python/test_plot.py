"""mmsim.plot and Result.plot: the run's Fig. 8 on matplotlib axes, the
thresholds read from the scenario the result ran (not the caller's later
edits), the mode line coloured by the mode table, one robot of a
cooperative run by its columns."""
import numpy as np
import pytest

import mmsim

matplotlib = pytest.importorskip("matplotlib")
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def threshold_lines(axes):
    """{label: y} of the horizontal lines of one Axes."""
    out = {}
    for line in axes.get_lines():
        y = np.asarray(line.get_ydata(), dtype=float)
        label = line.get_label()
        if not label.startswith("_") and len(y) == 2 and y[0] == y[1]:
            out[label] = float(y[0])
    return out


def test_plot_draws_the_thresholds_the_result_ran_with(tmp_path):
    scenario = mmsim.load("paper_3r")
    scenario.controller.rho_switch = 3.5
    scenario.controller.eps_e_switch = 0.2
    result = mmsim.run(scenario, duration=4)
    scenario.controller.rho_switch = 3.0  # after the run: the result keeps what it ran
    axes = result.plot()
    assert len(axes) == 4
    assert threshold_lines(axes[1]) == {"ρ = 5": 5.0, "ρ' = 3.5": 3.5}
    assert threshold_lines(axes[2]) == {"εᵉ = 0.05": 0.05, "εᵉ' = 0.2": 0.2}
    assert threshold_lines(axes[3]) == {"εᵐ = 0.05": 0.05, "εᵐ' = 0.15": 0.15, "δᵖ = 0.4": 0.4}
    # The data are the trace's: ||J+|| as is, |align|.
    jpinv = [l for l in axes[1].get_lines() if l.get_label().startswith("_")][0]
    assert np.array_equal(jpinv.get_ydata(), result.trace["jpinv"])
    align = [l for l in axes[3].get_lines() if l.get_label().startswith("_")][0]
    assert np.array_equal(align.get_ydata(), np.abs(result.trace["align"]))
    assert axes[3].get_xlim() == (0.0, 4.0)
    out = tmp_path / "fig8.png"
    axes[0].figure.savefig(out)
    assert out.read_bytes()[:4] == b"\x89PNG"
    plt.close("all")


def test_the_mode_line_follows_the_trace_in_the_mode_tables_colours():
    result = mmsim.run("paper_3r", duration=4)
    assert set(np.unique(result.trace["mode"])) >= {"e", "m"}
    axes = mmsim.plot(result)
    by_label = {l.get_label(): l for l in axes[0].get_lines()}
    e = by_label["e  end-effector task"]
    m = by_label["m  arm reconfigures"]
    assert matplotlib.colors.to_hex(e.get_color()) == "#0072b2"
    assert matplotlib.colors.to_hex(m.get_color()) == "#e69f00"
    # Drawn (not NaN) exactly where the trace is in that mode.
    assert np.array_equal(np.isfinite(e.get_ydata()), result.trace["mode"] == "e")
    assert np.array_equal(np.isfinite(m.get_ydata()), result.trace["mode"] == "m")
    plt.close("all")


def test_given_axes_are_drawn_on_and_a_cooperative_robot_by_its_columns():
    result = mmsim.run("coop_bar", duration=2, trace_every=10)
    fig, given = plt.subplots(4, 1)
    axes = mmsim.plot(result, ax=given, robot=1)
    assert [a is b for a, b in zip(axes, given)] == [True] * 4
    jpinv = [l for l in axes[1].get_lines() if l.get_label().startswith("_")][0]
    assert np.array_equal(jpinv.get_ydata(), result.trace["r1.jpinv"])
    assert threshold_lines(axes[1])["ρ = 5"] == result.scenario.robots[1].controller.rho
    with pytest.raises(ValueError, match="four Axes"):
        mmsim.plot(result, ax=given[:2])
    with pytest.raises(ValueError, match="robot 5"):
        mmsim.plot(result, robot=5)
    with pytest.raises(ValueError, match="no trace"):
        mmsim.plot(mmsim.run("paper_3r", duration=0.1, trace=False))
    plt.close("all")
