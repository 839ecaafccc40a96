"""A user's e law (Simulation(scenario, e_law=...)): it replaces the desired
EE velocity and nothing else, and the joint-space guarantees hold for any
law, checked by the suite's guarantee checker (tests/support/
guarantee_checker.hpp) and by the run monitor."""
import math

import numpy as np
import pytest

import mmsim
import mmsim_checker


def saturated_proportional(gain, v_max):
    def law(t, state, ref):
        v = gain * (ref - state.ee)
        n = math.hypot(v[0], v[1])
        return v * (v_max / n) if n > v_max else v

    return law


def run_checked(sim, steps):
    """Steps sim, checking every state; returns the checker and the EE speeds in e [m/s]."""
    checker = mmsim_checker.GuaranteeChecker(sim)
    checker.observe(sim)
    speeds = []
    ee, mode = sim.ee, sim.mode
    for _ in range(steps):
        sim.step()
        checker.observe(sim)
        if mode == "e" and sim.mode == "e":
            speeds.append(np.linalg.norm(sim.ee - ee) / sim.dt)
        ee, mode = sim.ee, sim.mode
    return checker, np.array(speeds)


def test_the_built_in_law_written_in_python_gives_the_same_trace():
    # paper_3r has a set-point: the built-in law is sat(k_e (p_ref - p_e), v_e_max).
    scenario = mmsim.load("paper_3r")
    k_e = scenario.controller.k_e
    own = mmsim.Simulation(scenario, e_law=lambda t, state, ref: k_e * (ref - state.ee))
    built_in = mmsim.Simulation(scenario)
    for _ in range(40):
        own.step(100)
        built_in.step(100)
        assert own.trace_row().tobytes() == built_in.trace_row().tobytes(), f"t = {own.t}"


def test_a_saturated_proportional_law_converges_with_every_guarantee():
    scenario = mmsim.load("paper_3r")
    sim = mmsim.Simulation(scenario, e_law=saturated_proportional(gain=2.0, v_max=0.4))
    checker, speeds = run_checked(sim, 20000)
    assert checker.violations == [], checker.report()
    summary = sim.summary
    assert summary["guarantees_kept"] is True, summary["violations"]
    assert summary["converged"] is True
    assert sim.mode == "e" and np.linalg.norm(sim.ee - sim.ref) <= scenario.sim.tolerance
    # It is the user's law that ran: the EE never went faster than its 0.4 m/s
    # in e (the scenario's v_e_max is 1.2 m/s), and it used most of it.
    assert speeds.max() <= 0.4 * (1 + 1e-6)
    assert speeds.max() > 0.3
    # m and p ran too: the hybrid controller still wraps the law.
    assert set(checker.sequence) >= {"e", "m"}


@pytest.mark.parametrize("name", ["paper_3r", "linear_limits", "prismatic_4"])
def test_an_adversarial_law_still_keeps_every_guarantee(name):
    # 5 m/s straight away from the platform: it drives the arm into its
    # singularity and its limits; (10), (11), the EE hold and the bounds
    # must hold regardless.
    def outward(t, state, ref):
        d = state.ee - state.pose[:2]
        return 5.0 * d / np.linalg.norm(d)

    sim = mmsim.Simulation(mmsim.load(name), e_law=outward)
    checker, speeds = run_checked(sim, 6000)
    assert checker.violations == [], checker.report()
    assert sim.summary["guarantees_kept"] is True, sim.summary["violations"]
    assert "m" in checker.sequence  # it was stopped by the switching, not by luck
    assert speeds.max() <= mmsim.load(name).controller.v_e_max * (1 + 1e-6)


def test_the_law_gets_time_state_and_reference():
    calls = []

    def law(t, state, ref):
        calls.append((t, state.q.copy(), state.ee.copy(), ref.copy(), state.jpinv, state.d_feas, state.align,
                       state.pose.copy(), state.J.copy(), state.mode))
        return (0.0, 0.0)

    sim = mmsim.Simulation(mmsim.load("paper_3r"), e_law=law)
    n0 = len(calls)
    sim.step(3)
    t, q, ee, ref, jpinv, d_feas, align, pose, J, mode = calls[-1]
    # The e law runs at the midpoint of each step: the last call was for the
    # step that starts now.
    assert t == pytest.approx(sim.t + 0.5 * sim.dt) and sim.t == pytest.approx(3 * sim.dt)
    assert len(calls) == n0 + 3
    assert np.array_equal(ref, sim.ref)
    assert q.shape == (3,) and J.shape == (2, 3) and pose.shape == (3,)
    assert jpinv == pytest.approx(1.0 / np.linalg.svd(J, compute_uv=False).min(), rel=1e-9)
    assert math.isfinite(d_feas) and mode in "et"
    assert np.linalg.norm(ee - sim.ee) < 1e-3


@pytest.mark.parametrize("value, message", [
    ((1.0, 2.0, 3.0), r"shape \(3,\) instead of \(2,\)"),
    (np.zeros((2, 1)), r"shape \(2, 1\) instead of \(2,\)"),
    ((float("nan"), 0.0), "not finite"),
    (np.array([np.inf, 0.0]), "not finite"),
    (("a", 0.0), "element 0 is not a number"),
    (None, r"shape \(\) instead of \(2,\)"),
    ("fast", "not an array of numbers"),
])
def test_a_bad_return_value_is_an_exception_that_says_why(value, message):
    with pytest.raises(ValueError, match=message) as e:
        mmsim.Simulation(mmsim.load("paper_3r"), e_law=lambda t, state, ref: value)
    assert "e_law returned" in str(e.value) and "2 finite numbers" in str(e.value)


def test_an_exception_in_the_law_stops_the_simulation_until_reset():
    fail = [False]

    def law(t, state, ref):
        if fail[0]:
            raise ZeroDivisionError("from the law")
        return 0.5 * (ref - state.ee)

    sim = mmsim.Simulation(mmsim.load("paper_3r"), e_law=law)
    sim.step(10)
    fail[0] = True
    with pytest.raises(ZeroDivisionError, match="from the law"):
        sim.step(10)
    with pytest.raises(RuntimeError, match="call reset"):
        sim.step()
    fail[0] = False
    sim.reset()
    sim.step(10)
    assert sim.steps == 10


def test_the_state_is_valid_during_the_call_only():
    kept = []
    sim = mmsim.Simulation(mmsim.load("paper_3r"), e_law=lambda t, state, ref: kept.append(state) or (0.0, 0.0))
    sim.step()
    with pytest.raises(RuntimeError, match="valid during the call only"):
        kept[-1].q
    del sim
    with pytest.raises(RuntimeError, match="valid during the call only"):
        kept[-1].ee


def test_e_law_must_be_callable():
    with pytest.raises(TypeError, match="e_law must be a callable"):
        mmsim.Simulation(mmsim.load("paper_3r"), e_law=3)


def test_an_e_law_cannot_step_or_reset_its_own_simulation():
    holder = {}

    def law(t, state, ref):
        if "sim" in holder:
            holder["sim"].step()
        return np.zeros(2)

    sim = mmsim.Simulation(mmsim.load("paper_3r"), e_law=law)
    holder["sim"] = sim
    with pytest.raises(Exception) as err:
        sim.step(5)
    assert "while this simulation's step or reset was running" in str(err.value), str(err.value)
    del holder["sim"]
    sim.reset()  # usable again once reset
    sim.step(5)
    assert sim.steps == 5


def without_wall(summary):
    return {k: v for k, v in summary.items() if k != "wall_s"}


def test_run_with_a_law_is_simulation_with_it_and_the_built_in_law_is_run():
    scenario = mmsim.load("paper_3r")
    k_e = scenario.controller.k_e
    built_in_in_python = mmsim.run(scenario, duration=6, trace_every=10,
                                   e_law=lambda t, state, ref: k_e * (ref - state.ee))
    plain = mmsim.run(scenario, duration=6, trace_every=10)
    assert built_in_in_python.trace.tobytes() == plain.trace.tobytes()
    assert without_wall(built_in_in_python.summary) == without_wall(plain.summary)
    # Another law: run() gives what a Simulation with it gives, step for step.
    law = saturated_proportional(gain=2.0, v_max=0.4)
    result = mmsim.run(scenario, duration=6, trace_every=100, e_law=law)
    sim = mmsim.Simulation(scenario, e_law=law)
    rows = [sim.trace_row()]
    for _ in range(60):
        sim.step(100)
        rows.append(sim.trace_row())
    assert result.trace.tobytes() == np.array(rows).tobytes()
    assert without_wall(result.summary) == without_wall(sim.summary)
    assert result.summary["guarantees_kept"] is True


def test_sweep_with_a_law_has_the_clis_columns_and_keeps_the_guarantees():
    scenario = mmsim.load("paper_3r")
    k_e = scenario.controller.k_e
    with pytest.warns(mmsim.ScenarioWarning, match="one thread"):
        own = mmsim.sweep(scenario, samples=6, seed=2, duration=8, e_law=lambda t, state, ref: k_e * (ref - state.ee))
    plain = mmsim.sweep(scenario, samples=6, seed=2, duration=8, threads=2)
    assert own.dtype.names == plain.dtype.names
    for name in own.dtype.names:
        if name != "wall_s":
            assert np.array_equal(own[name], plain[name], equal_nan=own.dtype[name].kind == "f"), name

    def outward(t, state, ref):
        d = state.ee - state.pose[:2]
        return 5.0 * d / np.linalg.norm(d)

    adversarial = mmsim.sweep(scenario, samples=6, seed=2, duration=8, threads=1, e_law=outward)
    ok = adversarial[adversarial["status"] == "ok"]
    assert len(ok) == 6
    for flag in ("viol_rho", "viol_eps_e", "viol_ee_hold", "viol_dwell"):
        assert not ok[flag].any(), flag
    # It is the law that ran: away from the target, nothing converges.
    assert not (ok["converged"] == 1).any()
    with pytest.raises(ValueError, match="one robot"):
        mmsim.sweep("coop_bar", samples=1, duration=1, threads=1, e_law=outward)
    with pytest.raises(TypeError, match="e_law must be a callable"):
        mmsim.run("paper_3r", duration=1, e_law=3)
