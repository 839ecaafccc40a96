"""mmsim.sweep against mmsim-headless sweep: the same rows."""
import csv
import math

import numpy as np
import pytest

import mmsim


def cli_rows(cli, tmp_path, *args):
    out = tmp_path / "sweep.csv"
    cli("sweep", *args, "--out", out)
    lines = [l for l in out.read_text().splitlines() if not l.startswith("#")]
    reader = csv.reader(lines)
    header = next(reader)
    return header, list(reader)


def assert_rows_equal(array, header, rows):
    assert list(array.dtype.names) == header
    assert len(array) == len(rows)
    for i, row in enumerate(rows):
        for name, text in zip(header, row):
            if name == "wall_s":
                continue
            value = array[name][i]
            if isinstance(value, str):
                assert value == text, (i, name)
            elif text == "":
                assert math.isnan(value), (i, name)
            else:
                expected = float(text)
                assert value == expected or (math.isnan(value) and math.isnan(expected)), (i, name, value, text)


def test_sweep_equals_the_cli(cli, tmp_path):
    header, rows = cli_rows(cli, tmp_path, "paper_3r", "--samples", "6", "--seed", "3", "--threads", "2",
                            "--duration", "4")
    array = mmsim.sweep(mmsim.load("paper_3r"), samples=6, seed=3, threads=2, duration=4)
    assert_rows_equal(array, header, rows)
    assert set(array["status"]) <= {"ok", "rejected", "nonfinite"}
    assert array["index"].tolist() == list(range(6))


def test_sweep_with_vary_and_set_equals_the_cli(cli, tmp_path):
    header, rows = cli_rows(cli, tmp_path, "paper_3r", "--samples", "5", "--seed", "11", "--threads", "1",
                            "--duration", "3", "--vary", "controller.k_e=0.5:2", "--set", "controller.rho_switch=3.8",
                            "--margin", "0.3", "--target-radius", "2")
    scenario = mmsim.load("paper_3r", set={"controller.rho_switch": "3.8"})
    array = mmsim.sweep(scenario, samples=5, seed=11, threads=1, duration=3, vary=["controller.k_e=0.5:2"],
                        margin=0.3, target_radius=2)
    assert_rows_equal(array, header, rows)
    assert np.all((array["controller.k_e"] >= 0.5) & (array["controller.k_e"] <= 2))


def test_threads_do_not_change_the_rows():
    scenario = mmsim.load("paper_3r")
    a = mmsim.sweep(scenario, samples=4, seed=5, threads=1, duration=2)
    b = mmsim.sweep(scenario, samples=4, seed=5, threads=2, duration=2)
    for name in a.dtype.names:
        if name != "wall_s":
            assert np.array_equal(a[name], b[name], equal_nan=a.dtype[name].kind == "f"), name


def test_early_stop_false_is_no_early_stop(cli, tmp_path):
    # k_e = 4 and near targets: samples 1 to 3 of seed 3 settle before 12 s.
    args = ("paper_3r", "--samples", "4", "--seed", "3", "--duration", "12", "--set", "controller.k_e=4",
            "--target-radius", "2")
    scenario = mmsim.load("paper_3r", set={"controller.k_e": "4"})
    early = mmsim.sweep(scenario, samples=4, seed=3, threads=2, duration=12, target_radius=2)
    full = mmsim.sweep(scenario, samples=4, seed=3, threads=2, duration=12, target_radius=2, early_stop=False)
    assert_rows_equal(early, *cli_rows(cli, tmp_path, *args))
    assert_rows_equal(full, *cli_rows(cli, tmp_path, *args, "--no-early-stop"))
    assert full["steps"].tolist() == [12000] * 4
    assert sum(early["steps"] < 12000) >= 2


def test_bad_sweep_arguments_raise_the_cli_message(cli, tmp_path):
    r = cli("sweep", "paper_3r", "--samples", "2", "--vary", "controller.k_e=2", "--out", tmp_path / "x.csv", ok=(2,))
    with pytest.raises(mmsim.InputError) as e:
        mmsim.sweep(mmsim.load("paper_3r"), samples=2, vary=["controller.k_e=2"])
    assert str(e.value) in r.stderr


@pytest.mark.parametrize("kw, says", [({"duration": float("inf")}, "duration: expected a finite number > 0"),
                                      ({"margin": float("nan")}, "margin: expected a finite number >= 0"),
                                      ({"target_radius": float("inf")}, "target_radius: expected a finite number > 0"),
                                      ({"vary": ["sim.dt=1e-9:1e-3"], "duration": 60},
                                       "more than 1e10 steps")])
def test_bad_sweep_arguments_are_refused_with_the_rule(kw, says):
    with pytest.raises(mmsim.InputError) as err:
        mmsim.sweep(mmsim.load("paper_3r"), samples=2, **kw)
    assert says in str(err.value), str(err.value)


def test_compare_pairs_by_sample_as_an_independent_count_does(cli, tmp_path):
    rows = mmsim.sweep("paper_3r", samples=16, seed=4, duration=15, compare="controller.rho_switch=3.5,4.5")
    assert rows.dtype.names[:4] == ("index", "sample", "controller.rho_switch", "status")
    assert rows["controller.rho_switch"].dtype.kind == "U"
    [c] = mmsim.compare(rows)
    a = rows[rows["controller.rho_switch"] == "3.5"]
    b = rows[rows["controller.rho_switch"] == "4.5"]
    assert np.array_equal(a["sample"], np.arange(16)) and np.array_equal(b["sample"], np.arange(16))
    ca, cb = a["converged"] == 1, b["converged"] == 1
    ta, tb = a["t_converged"], b["t_converged"]
    assert c["pairs"] == 16
    assert (c["a"]["converged"], c["b"]["converged"]) == (int(ca.sum()), int(cb.sum()))
    assert c["a"]["faster"] == int((ca & (~cb | (ta < tb))).sum())
    assert c["b"]["faster"] == int((cb & (~ca | (tb < ta))).sum())
    both = ca & cb
    assert c["both_converged"] == int(both.sum())
    assert c["median"] == pytest.approx(float(np.median(tb[both] - ta[both])))
    assert c["interval"][0] <= c["median"] <= c["interval"][1]
    # The CLI's comparison of the same sweep prints the same numbers.
    r = cli("sweep", "paper_3r", "--samples", 16, "--seed", 4, "--duration", 15, "--compare",
            "controller.rho_switch=3.5,4.5", "--out", tmp_path / "c.csv")
    assert c["text"].split("\n", 2)[2] in r.stderr
    # Two sweeps' rows, given apart.
    other = mmsim.compare(a, b, labels=("3.5", "4.5"))
    assert other["differences"] == c["differences"] and other["text"].startswith("compare          A: 3.5")
    with pytest.raises(ValueError, match="hold only controller.rho_switch = 3.5"):
        mmsim.compare(a)
    with pytest.raises(ValueError, match="not a compare= sweep"):
        mmsim.compare(mmsim.sweep("paper_3r", samples=2, duration=1))
