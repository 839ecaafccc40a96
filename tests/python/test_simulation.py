"""mmsim.Simulation: stepped by hand, it gives run()'s trace, and its
attributes are the trace's values."""
import numpy as np
import pytest

import mmsim


def stepped_rows(sim, steps, every=1):
    rows = [sim.trace_row()]
    for k in range(1, steps + 1):
        sim.step()
        if k % every == 0 or k == steps:
            rows.append(sim.trace_row())
    return np.array(rows, dtype=rows[0].dtype)


@pytest.mark.parametrize("name", ["paper_3r", "path_circle", "obstacle_push", "linear_limits"])
def test_same_trace_as_run(name):
    scenario = mmsim.load(name)
    rows = stepped_rows(mmsim.Simulation(scenario), 1500, every=3)
    result = mmsim.run(scenario, duration=1.5, trace_every=3)
    assert rows.dtype == result.trace.dtype
    assert rows.tobytes() == result.trace.tobytes()


def test_step_n_is_n_steps():
    scenario = mmsim.load("paper_3r")
    a, b = mmsim.Simulation(scenario), mmsim.Simulation(scenario)
    a.step(1234)
    for _ in range(1234):
        b.step()
    assert a.steps == b.steps == 1234
    assert a.trace_row().tobytes() == b.trace_row().tobytes()


def test_attributes_are_the_trace_values():
    sim = mmsim.Simulation(mmsim.load("paper_3r"))
    sim.step(2500)
    row = sim.trace_row()
    assert sim.t == row["t"] == pytest.approx(2.5)
    assert sim.mode == row["mode"] and sim.mode in "empt"
    assert sim.transition == (row["from"], row["to"])
    assert np.array_equal(sim.q, [row["q1"], row["q2"], row["q3"]])
    assert np.array_equal(sim.pose, [row["x"], row["y"], row["theta"]])
    assert np.array_equal(sim.ee, [row["ee_x"], row["ee_y"]])
    assert np.array_equal(sim.ref, [row["ref_x"], row["ref_y"]])
    assert (sim.jpinv, sim.d_feas, sim.align, sim.path_s) == (row["jpinv"], row["d_feas"], row["align"], row["s"])
    u_v, u_w, u_q = sim.controls
    assert (u_v, u_w) == (row["u_v"], row["u_w"])
    assert np.array_equal(u_q, [row["u_q1"], row["u_q2"], row["u_q3"]])
    assert sim.J.shape == (2, 3)
    # J^+ from J itself: 1 / sigma_min.
    assert sim.jpinv == pytest.approx(1.0 / np.linalg.svd(sim.J, compute_uv=False).min(), rel=1e-9)


def test_summary_equals_runs():
    scenario = mmsim.load("paper_3r")
    sim = mmsim.Simulation(scenario)
    sim.step(20000)
    expected = mmsim.run(scenario, trace=False).summary
    got = sim.summary
    for s in (expected, got):
        s.pop("wall_s")
    assert got == expected and got["converged"] is True


def test_reset_starts_over():
    sim = mmsim.Simulation(mmsim.load("path_circle"))
    first = stepped_rows(sim, 700)
    sim.reset()
    assert sim.t == 0.0 and sim.steps == 0
    assert stepped_rows(sim, 700).tobytes() == first.tobytes()


@pytest.mark.parametrize("name", ["obstacle_push", "paper_3r"])
def test_reset_starts_over_from_the_files_target(name):
    # [push] moves the set-point every step, and set_target() moves it too:
    # after reset() the run is the file's again, step for step.
    fresh = stepped_rows(mmsim.Simulation(mmsim.load(name)), 1500)
    sim = mmsim.Simulation(mmsim.load(name))
    sim.step(3000)
    sim.set_target(0.5, -0.5)
    sim.step(10)
    sim.reset()
    assert stepped_rows(sim, 1500).tobytes() == fresh.tobytes()


def test_set_target_moves_the_reference_and_the_ee_follows():
    sim = mmsim.Simulation(mmsim.load("paper_3r"))
    sim.step(100)
    sim.set_target(2.0, 1.5)
    assert np.array_equal(sim.ref, [2.0, 1.5])
    sim.step(30000)
    assert sim.mode == "e"
    assert np.linalg.norm(sim.ee - [2.0, 1.5]) < 1e-3


def test_cooperative_scenario_is_refused_with_a_reason():
    with pytest.raises(ValueError, match="Simulation runs one robot"):
        mmsim.Simulation(mmsim.load("coop_bar"))


def test_negative_step_count_is_refused():
    sim = mmsim.Simulation(mmsim.load("paper_3r"))
    with pytest.raises(ValueError, match="n >= 0"):
        sim.step(-1)
