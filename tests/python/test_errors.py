"""Bad keys and bad values: a Python exception (mmsim.InputError, a
ValueError) whose message is the CLI's, naming the same key."""
import pytest

import mmsim


def cli_error(cli, *args):
    r = cli("run", *args, "--duration", "0.001", ok=(2,))
    prefix = "mmsim-headless: error: "
    assert r.stderr.startswith(prefix), r.stderr
    return r.stderr[len(prefix):].rstrip("\n")


@pytest.mark.parametrize("key, value, text", [
    ("controller.rhoo", 6.0, "6.0"),               # a misspelt key
    ("controller.rho_switch", 6.0, "6.0"),         # rho' < rho broken
    ("controller.k_e", -1.0, "-1.0"),              # must be > 0
    ("controller.platform_assist", 3, "3"),        # a flag needs true or false
    ("sim.dt", 0.5, "0.5"),                        # the step against dtau^t
    ("controller.u_q_max", [1.0, 2.0], "[1.0, 2.0]"),  # one per joint
])
def test_load_with_a_bad_set_raises_the_cli_message(cli, key, value, text):
    expected = cli_error(cli, "paper_3r", "--set", f"{key}={text}")
    with pytest.raises(mmsim.InputError) as e:
        mmsim.load("paper_3r", set={key: value})
    assert str(e.value) == expected
    assert isinstance(e.value, ValueError)
    assert e.value.key


def test_an_attribute_write_is_checked_as_set_and_leaves_the_scenario_unchanged(cli):
    scenario = mmsim.load("paper_3r")
    expected = cli_error(cli, "paper_3r", "--set", "controller.rho_switch=6.0")
    with pytest.raises(mmsim.InputError) as e:
        scenario.controller.rho_switch = 6.0
    assert str(e.value) == expected
    assert e.value.key == "controller.rho_switch"
    assert scenario.controller.rho_switch == 4.0
    assert scenario.overrides == {}
    # A good value goes in, and reads back.
    scenario.controller.rho_switch = 3.5
    assert scenario.controller.rho_switch == 3.5
    assert scenario["controller.rho_switch"] == 3.5
    assert scenario.overrides == {"controller.rho_switch": "3.5"}


def test_a_write_against_an_earlier_write_names_the_same_key_as_the_cli(cli):
    scenario = mmsim.load("paper_3r", set={"controller.rho": 6.0})
    expected = cli_error(cli, "paper_3r", "--set", "controller.rho=6.0", "--set", "controller.rho_switch=6.5")
    with pytest.raises(mmsim.InputError) as e:
        scenario.controller.rho_switch = 6.5
    assert str(e.value) == expected


def test_any_key_can_be_set_with_the_cli_rules(cli):
    scenario = mmsim.load("paper_3r")
    scenario.set("joints.2.min", -1.5)
    assert scenario.overrides == {"joints.2.min": "-1.5"}
    expected = cli_error(cli, "paper_3r", "--set", "joints.2.min=5.0")
    with pytest.raises(mmsim.InputError) as e:
        scenario.set("joints.2.min", 5.0)
    assert str(e.value) == expected


def test_an_unknown_scenario_raises_the_cli_message(cli):
    expected = cli_error(cli, "no_such_scenario")
    with pytest.raises(mmsim.InputError) as e:
        mmsim.load("no_such_scenario")
    assert str(e.value) == expected


def test_reading_an_unknown_parameter_suggests_the_near_one():
    scenario = mmsim.load("paper_3r")
    with pytest.raises(KeyError, match="did you mean 'controller.rho'"):
        scenario.controller.rhoo
    with pytest.raises(KeyError):
        scenario["sim.dtt"]


def test_parameters_read_as_the_file_gives_them():
    scenario = mmsim.load("paper_3r")
    assert scenario.controller.rho == 5.0
    assert scenario.controller.predictive_switch is True
    assert scenario.sim.dt == 0.001
    assert list(scenario.controller.u_q_max) == [2.0, 2.0, 2.0]  # the file's one number, for every joint
    assert "controller.rho_switch" in mmsim.keys() and "sim.dt" in mmsim.keys()
    assert "rho_switch" in dir(scenario.controller)


def test_bad_run_arguments_raise():
    scenario = mmsim.load("paper_3r")
    with pytest.raises(mmsim.InputError, match="duration"):
        mmsim.run(scenario, duration=-1)
    with pytest.raises(mmsim.InputError, match="trace_every"):
        mmsim.run(scenario, duration=1, trace_every=0)
    with pytest.raises(mmsim.InputError, match="size"):
        mmsim.render(scenario, size=(4, 4))
    with pytest.raises(TypeError, match="cannot write a dict"):
        scenario.controller.k_e = {}


def test_a_cooperative_scenario_reads_and_writes_each_robots_controller():
    coop = mmsim.load("coop_bar")
    assert coop.cooperative and len(coop.robots) == coop.num_robots == 2
    before = coop.robots[0].controller.eps_e_switch
    coop.robots[1].controller.eps_e_switch = 0.4
    assert coop.robots[1].controller.eps_e_switch == 0.4
    assert coop["robots.1.controller.eps_e_switch"] == 0.4
    assert coop.robots[0].controller.eps_e_switch == before
    assert coop.overrides == {"robots.1.controller.eps_e_switch": "0.4"}
    # One robot has no robots.I. keys, and a transport has no single controller.
    with pytest.raises(AttributeError, match="one controller per robot"):
        coop.controller
    with pytest.raises(KeyError, match="robots.I.controller.rho"):
        coop["controller.rho"]
    with pytest.raises(KeyError, match="I from 0 to 1"):
        coop["robots.2.controller.rho"]
    single = mmsim.load("paper_3r")
    assert single.robots == []
    with pytest.raises(KeyError, match="drop the prefix"):
        single["robots.0.controller.rho"]
    # The sim keys are shared: no prefix.
    assert coop.sim.dt == coop["sim.dt"]


REFUSED = {"joints.2.min": 1.05, "joints.2.max": 1.95, "controller.dtau_t": 0.2}


def test_check_lists_every_condition_and_the_fixes_of_a_refused_one(cli):
    rows = mmsim.check("paper_3r", set=REFUSED)
    failed = [r for r in rows if not r["ok"] and r["severity"] == "error"]
    assert [r["id"] for r in failed] == ["dwell_distance"]
    row = failed[0]
    assert row["about"] == "joint 2 (revolute, joints.2)"
    assert row["margin"] < 0
    assert row["fixes"]
    # The CLI's check names the same fixes.
    r = cli("check", "paper_3r", *[a for k, v in REFUSED.items() for a in ("--set", f"{k}={v}")], ok=(2,))
    for f in row["fixes"]:
        assert "passes alone: " + f["text"] in r.stdout
        # Each passes alone: the scenario then loads.
        mmsim.load("paper_3r", set={**REFUSED, f["key"]: f["to"]})
    with pytest.raises(mmsim.InputError):
        mmsim.load("paper_3r", set=REFUSED)


def test_fix_returns_a_scenario_that_loads_and_runs():
    scenario, changes = mmsim.fix("paper_3r", set=REFUSED)
    assert changes and all(k.startswith("controller.") or k.endswith(".q_star") for k in changes)
    for k, v in REFUSED.items():
        assert scenario.overrides[k] == mmsim._core._toml_value(v)
    result = mmsim.run(scenario, duration=2.0, trace=False)
    assert result.summary["guarantees_kept"]
    # An accepted scenario needs no change.
    assert mmsim.fix("paper_3r")[1] == {}


@pytest.mark.parametrize("call, message", [
    (lambda: mmsim.run("paper_3r", duration="10"), "run(): duration takes a number [s] or None, not str '10'"),
    (lambda: mmsim.run("paper_3r", trace_every=2.5), "run(): trace_every takes a whole number, not float 2.5"),
    (lambda: mmsim.render("paper_3r", size=640), "render(): size takes (width, height) in pixels, e.g. (640, 360)"),
    (lambda: mmsim.sweep("paper_3r", samples="5"), "sweep(): samples takes a whole number, not str '5'"),
    (lambda: mmsim.animate("paper_3r", "x.gif", fps="fast"), "animate(): fps takes a number [frames per second]"),
])
def test_a_wrong_type_names_the_argument_and_what_it_takes(call, message):
    with pytest.raises(TypeError) as e:
        call()
    assert message in str(e.value)
    assert "_run" not in str(e.value) and "incompatible function arguments" not in str(e.value)


def test_threads_0_is_every_core_in_the_cli_too(cli, tmp_path):
    r = cli("sweep", "--samples", 2, "--duration", 1, "--threads", 0, "--out", tmp_path / "s.csv")
    assert "wrote" in r.stderr
