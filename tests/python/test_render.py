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


def test_animate_writes_the_clis_video(cli, tmp_path):
    """mmsim.animate gives the bytes of render --video for the same run and
    options (ffmpeg is deterministic on the same frames), from a scenario or
    from a result (its scenario, as edited, and its duration)."""
    scenario = mmsim.load("paper_3r")
    scenario.controller.rho_switch = 3.5
    cli("render", "paper_3r", "--set", "controller.rho_switch=3.5", "--video", tmp_path / "cli.gif", "--fps", "5",
        "--size", "160x90", "--duration", "2")
    assert mmsim.animate(scenario, tmp_path / "py.gif", fps=5, size=(160, 90), duration=2) == tmp_path / "py.gif"
    assert (tmp_path / "py.gif").read_bytes() == (tmp_path / "cli.gif").read_bytes()
    result = mmsim.run(scenario, duration=2)
    mmsim.animate(result, tmp_path / "result.gif", fps=5, size=(160, 90))
    assert (tmp_path / "result.gif").read_bytes() == (tmp_path / "cli.gif").read_bytes()
    with Image.open(tmp_path / "py.gif") as gif:
        assert gif.size == (160, 90) and gif.n_frames == 11


def test_animate_refuses_before_writing(tmp_path):
    for path, size, key in ((tmp_path / "x.avi", (160, 90), "path"), (tmp_path / "x.mp4", (161, 90), "size")):
        with pytest.raises(mmsim.InputError) as e:
            mmsim.animate("paper_3r", path, size=size, duration=1)
        assert e.value.key == key and str(path) in str(e.value)
    with pytest.raises(mmsim.InputError, match="fps"):
        mmsim.animate("paper_3r", tmp_path / "x.gif", fps=5000, duration=1)
    assert list(tmp_path.iterdir()) == []


def test_a_result_shows_as_its_chart_in_a_notebook():
    pytest.importorskip("matplotlib")
    png = mmsim.run("paper_3r", duration=2)._repr_png_()
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    assert mmsim.run("paper_3r", duration=1, trace=False)._repr_png_() is None
