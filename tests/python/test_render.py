"""mmsim.render against mmsim-headless render: the same pixels."""
import json

import numpy as np
import pytest
from PIL import Image

import mmsim


def cli_frames(cli, tmp_path, name, *args):
    frames = tmp_path / "frames"
    cli("render", name, "--frames", frames, *args)
    index = json.loads((frames / "frames.json").read_text())
    return [np.asarray(Image.open(frames / f"frame_{f['index']:06d}.png").convert("RGB")) for f in index["frames"]]


def test_scenario_and_stepped_simulation_give_the_cli_frames(cli, tmp_path):
    frames = cli_frames(cli, tmp_path, "paper_3r", "--size", "320x180", "--fps", "1", "--duration", "2")
    scenario = mmsim.load("paper_3r")
    first = mmsim.render(scenario, size=(320, 180))
    assert first.shape == (180, 320, 3) and first.dtype == np.uint8
    assert np.array_equal(first, frames[0])
    sim = mmsim.Simulation(scenario)
    assert np.array_equal(mmsim.render(sim, size=(320, 180)), frames[0])
    # Later frames carry the trail and the ghosts of the steps before.
    for k in (1, 2):
        sim.step(1000)
        assert np.array_equal(mmsim.render(sim, size=(320, 180)), frames[k]), f"frame {k}"


def test_walls_and_props_give_the_cli_frames(cli, tmp_path):
    frames = cli_frames(cli, tmp_path, "obstacle_push", "--size", "256x144", "--fps", "2", "--duration", "1")
    sim = mmsim.Simulation(mmsim.load("obstacle_push"))
    assert np.array_equal(mmsim.render(sim, size=(256, 144)), frames[0])
    sim.step(1000)
    assert np.array_equal(mmsim.render(sim, size=(256, 144)), frames[2])


def test_cooperative_scenario_gives_the_cli_first_frame(cli, tmp_path):
    frames = cli_frames(cli, tmp_path, "coop_triangle", "--size", "320x180", "--duration", "0.01")
    assert np.array_equal(mmsim.render(mmsim.load("coop_triangle"), size=(320, 180)), frames[0])


def test_panel_gives_the_cli_first_frame(cli, tmp_path):
    frames = cli_frames(cli, tmp_path, "paper_3r", "--size", "960x540", "--duration", "0.01", "--panel")
    panel = mmsim.render(mmsim.load("paper_3r"), size=(960, 540), panel=True)
    assert np.array_equal(panel, frames[0])
    assert not np.array_equal(panel, mmsim.render(mmsim.load("paper_3r"), size=(960, 540)))


def test_panel_sections_give_the_cli_first_frame(cli, tmp_path):
    frames = cli_frames(cli, tmp_path, "paper_3r", "--size", "960x540", "--duration", "0.01", "--panel",
                        "--panel-sections", "switching,joints")
    scenario = mmsim.load("paper_3r")
    chosen = mmsim.render(scenario, size=(960, 540), panel=True, panel_sections=["switching", "joints"])
    assert np.array_equal(chosen, frames[0])
    assert np.array_equal(mmsim.render(scenario, size=(960, 540), panel=True, panel_sections="switching,joints"),
                          chosen)
    assert not np.array_equal(chosen, mmsim.render(scenario, size=(960, 540), panel=True))


@pytest.mark.parametrize("sections, panel, rule", [
    (["switching", "jionts"], True, "unknown section 'jionts'; give a comma-separated list of simulation,"),
    (["joints", "joints"], True, "section 'joints' is given twice"),
    ([], True, "no section named"),
    (["joints"], False, "needs panel=True"),
])
def test_bad_panel_sections_are_refused_with_the_rule(sections, panel, rule):
    with pytest.raises(mmsim.InputError) as e:
        mmsim.render(mmsim.load("paper_3r"), size=(320, 180), panel=panel, panel_sections=sections)
    assert "panel_sections" in str(e.value) and rule in str(e.value), str(e.value)


def test_overrides_change_the_picture_as_in_the_cli(cli, tmp_path):
    frames = cli_frames(cli, tmp_path, "paper_3r", "--size", "200x120", "--duration", "0.01", "--set",
                        "platform.theta=-2.0", "--set", "target.x=0.5")
    scenario = mmsim.load("paper_3r", set={"platform.theta": -2.0})
    scenario.set("target.x", 0.5)
    assert np.array_equal(mmsim.render(scenario, size=(200, 120)), frames[0])
