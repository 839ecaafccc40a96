"""mmsim for Python: load a scenario, run it, step it, render it, sweep it.

A thin layer over mmsim's C++ core (the extension mmsim._core): the
controller, the loader's rules, the trace, the summary, the renderer and the
sweep are the ones mmsim-headless uses. docs/python.md walks through it.

    import mmsim
    scenario = mmsim.load("paper_3r", set={"controller.rho_switch": 3.5})
    result = mmsim.run(scenario)
    result.summary["converged"], result.trace["jpinv"]
"""
import json
import os as _os
import warnings as _warnings

import numpy as _np


def _data_dirs():
    """Where this copy of the package finds the shipped scenarios and the
    fonts: a pip-installed one in its own folder (mmsim/scenarios,
    mmsim/fonts); a cmake-installed one under its prefix
    (P/lib/python3*/dist-packages/mmsim -> P/share/mmsim/scenarios, the
    system's fonts); one in a build tree, the source tree's scenarios
    (_build_paths.py, never installed). "" where there is none."""
    here = _os.path.dirname(_os.path.abspath(__file__))
    own = _os.path.join(here, "scenarios")
    fonts = _os.path.join(here, "fonts")
    fonts = fonts if _os.path.isdir(fonts) else ""
    if _os.path.isdir(own):
        return own, fonts
    try:
        from . import _build_paths
        return _build_paths.SCENARIO_DIR, fonts
    except ImportError:
        pass
    installed = _os.path.normpath(_os.path.join(here, "..", "..", "..", "..", "share", "mmsim", "scenarios"))
    return (installed if _os.path.isdir(installed) else ""), fonts


from . import _core  # noqa: E402
from ._core import InputError, IoError, LawState, Simulation as _Simulation  # noqa: E402

# For this process only: $MMSIM_SCENARIO_DIR and $MMSIM_FONT_DIR, when
# set, still come first (docs/library.md), and the programs the interpreter
# starts (mmsim-headless) find their own.
_core._set_data_dirs(*_data_dirs())

__all__ = ["load", "check", "fix", "run", "Simulation", "render", "animate", "plot", "sweep", "compare", "keys",
           "Scenario", "Result", "InputError", "ScenarioWarning"]


class ScenarioWarning(UserWarning):
    """A failed warning condition of the loader (the CLI prints these on stderr)."""


def keys():
    """The parameter table's keys, e.g. 'controller.rho_switch', in its order."""
    return [k for k, _, _ in _core._param_keys()]


_SECTIONS = {}
for _key, _unit, _meaning in _core._param_keys():
    _section, _name = _key.split(".", 1)
    _SECTIONS.setdefault(_section, {})[_name] = (_unit, _meaning)


class _Section:
    """scenario.controller, scenario.sim: the parameters as attributes."""

    def __init__(self, scenario, section, prefix=""):
        object.__setattr__(self, "_scenario", scenario)
        object.__setattr__(self, "_section", section)
        object.__setattr__(self, "_prefix", prefix)  # "robots.I." for robot I of a cooperative scenario

    def __getattr__(self, name):
        if name.startswith("_"):
            raise AttributeError(name)
        return self._scenario._core.get(f"{self._prefix}{self._section}.{name}")

    def __setattr__(self, name, value):
        self._scenario.set(f"{self._prefix}{self._section}.{name}", value)

    def __dir__(self):
        return sorted(_SECTIONS[self._section])

    def __repr__(self):
        values = ", ".join(f"{n}={getattr(self, n)!r}" for n in _SECTIONS[self._section])
        return f"<{self._prefix}{self._section}: {values}>"


class _Robot:
    """scenario.robots[I]: robot I of a cooperative scenario; its
    controller's parameters as attributes, as robots.I.controller.KEY."""

    def __init__(self, scenario, index):
        self.index = index
        self.controller = _Section(scenario, "controller", f"robots.{index}.")

    def __repr__(self):
        return f"<robot {self.index}>"


class Scenario:
    """A loaded scenario. Parameters read and write as attributes,
    scenario.controller.rho_switch or scenario.sim.dt, or by key,
    scenario["controller.rho_switch"]. A write goes through the loader as
    --set KEY=VALUE does, so it obeys the same rules, and a bad value raises
    InputError with the CLI's message and leaves the scenario as it was.
    Scenario.set(key, value) writes any key --set takes (joints.2.min, ...).
    """

    def __init__(self, core):
        self._core = core

    @property
    def controller(self):
        if self.cooperative:
            raise AttributeError(
                f"a cooperative scenario has one controller per robot: scenario.robots[I].controller, "
                f"I from 0 to {self.num_robots - 1}")
        return _Section(self, "controller")

    @property
    def robots(self):
        """Robot I of a cooperative scenario, whose controller reads and
        writes as scenario.robots[I].controller.KEY; [] for one robot."""
        return [_Robot(self, i) for i in range(self.num_robots)] if self.cooperative else []

    @property
    def sim(self):
        return _Section(self, "sim")

    name = property(lambda self: self._core.name)
    source = property(lambda self: self._core.source)
    n_joints = property(lambda self: self._core.n_joints)
    num_robots = property(lambda self: self._core.num_robots)
    cooperative = property(lambda self: self._core.cooperative)
    warnings = property(lambda self: list(self._core.warnings))
    overrides = property(lambda self: dict(self._core.overrides), doc="The --set values in force, as TOML text.")

    def set(self, key, value):
        before = set(self._core.warnings)
        self._core.set(key, value)
        _warn(w for w in self._core.warnings if w not in before)

    def get(self, key):
        return self._core.get(key)

    def __getitem__(self, key):
        return self._core.get(key)

    def __setitem__(self, key, value):
        self.set(key, value)

    def copy(self):
        return Scenario(self._core.copy())

    def __repr__(self):
        sets = "".join(f" --set {k}={v}" for k, v in self.overrides.items())
        return f"<mmsim.Scenario {self.name!r} ({self.source}){sets}>"


def _warn(messages):
    for m in messages:
        _warnings.warn(m, ScenarioWarning, stacklevel=3)


def load(name_or_path="", set=None):
    """A scenario by name (assets/scenarios/NAME.toml), path, or '' for the
    built-in paper_3r; set: {key: value} overrides, applied as --set."""
    scenario = Scenario(_core._load(str(name_or_path), set))
    _warn(scenario.warnings)
    return scenario


def _arg_and_sets(scenario, set):
    """The name or path, and the --set values, of a scenario given as a name
    (with set) or as an mmsim.Scenario (its own overrides, then set)."""
    if isinstance(scenario, Scenario):
        sets = dict(scenario.overrides)
        sets.update(set or {})
        return scenario._core.arg, sets
    return str(scenario), set


def check(scenario="", set=None):
    """Every load-time condition of a scenario (a name, a path or an
    mmsim.Scenario; set: {key: value} as --set), as `mmsim-headless check`
    lists them: one dict per condition and robot with id, ok, severity,
    about, rule, detail, meaning, value, bound, margin, keys, and for a failed
    error its fixes ({key, from, to, text}, each passing alone). Works on a
    scenario the loader refuses, which load() cannot return."""
    arg, sets = _arg_and_sets(scenario, set)
    return _core._check(arg, sets)


def fix(scenario="", set=None):
    """The nearest accepted scenario (check --fix): only controller keys and
    q* change. Returns (Scenario, {key: value} of the changes). Raises
    InputError naming the changes of q0, a limit or the geometry that would
    fix it when no such change does."""
    arg, sets = _arg_and_sets(scenario, set)
    fixed, changes, elsewhere = _core._fix(arg, sets)
    if not fixed:
        hint = ("; changes of q0, a limit or the geometry that would (each alone): " + ", ".join(elsewhere)
                if elsewhere else "")
        raise InputError(f"no change of the controller keys or q* alone makes {arg or 'the built-in paper_3r'} pass"
                         + hint)
    merged = dict(sets or {})
    merged.update(dict(changes))
    return load(arg, merged), dict(changes)


def _number(call, name, value, unit, optional=False):
    """value as a float, or TypeError naming the argument and what it takes."""
    if value is None and optional:
        return None
    if isinstance(value, bool) or not isinstance(value, (int, float, _np.integer, _np.floating)):
        takes = f"a number [{unit}]" + (" or None" if optional else "")
        raise TypeError(f"{call}: {name} takes {takes}, not {type(value).__name__} {value!r}")
    return float(value)


def _whole(call, name, value):
    if isinstance(value, bool) or not isinstance(value, (int, _np.integer)):
        raise TypeError(f"{call}: {name} takes a whole number, not {type(value).__name__} {value!r}")
    return int(value)


def _size(call, size):
    """(width, height) [px], or TypeError/ValueError saying what size takes."""
    try:
        width, height = size
    except (TypeError, ValueError):
        raise TypeError(f"{call}: size takes (width, height) in pixels, e.g. (640, 360), not {size!r}") from None
    return _whole(call, "size's width", width), _whole(call, "size's height", height)


def _core_of(scenario):
    if isinstance(scenario, Scenario):
        return scenario._core
    if isinstance(scenario, str):
        return _core._load(scenario, None)
    raise TypeError(f"expected an mmsim.Scenario (mmsim.load) or a scenario name, not {type(scenario).__name__}")


class Result:
    """What run() returns: trace (structured array, the trace CSV's columns),
    summary (the JSON summary as a dict), scenario (a copy of the Scenario
    it ran, so that plot() draws the thresholds in force), duration [s],
    columns, to_pandas() and plot()."""

    def __init__(self, trace, summary, scenario=None, duration=None):
        self.trace = trace
        self.summary = summary
        self.scenario = scenario
        self.duration = duration

    @property
    def columns(self):
        return list(self.trace.dtype.names) if self.trace is not None else []

    def to_pandas(self):
        """The trace as a pandas DataFrame (pandas must be installed)."""
        import pandas
        return pandas.DataFrame.from_records(self.trace)

    def plot(self, ax=None, robot=0):
        """plot(self, ax, robot): see mmsim.plot."""
        return plot(self, ax=ax, robot=robot)

    def _repr_png_(self):
        """A notebook shows a result as its Fig. 8 chart (None without
        matplotlib or a trace: the notebook then shows repr())."""
        if self.trace is None or len(self.trace) == 0:
            return None
        try:
            from matplotlib.figure import Figure
        except ImportError:
            return None
        import io
        figure = Figure(figsize=(10, 8))
        plot(self, ax=figure.subplots(4, 1, sharex=True, gridspec_kw={"height_ratios": (1, 2, 2, 2)}))
        figure.tight_layout()
        out = io.BytesIO()
        figure.savefig(out, format="png", dpi=72)
        return out.getvalue()

    def __repr__(self):
        rows = 0 if self.trace is None else len(self.trace)
        return f"<mmsim.Result converged={self.summary.get('converged')} rows={rows}>"


def _scenario_of(scenario):
    """A Scenario of its own for a Result: later edits of the caller's do
    not change what the result says it ran."""
    if isinstance(scenario, Scenario):
        return scenario.copy()
    return Scenario(_core_of(scenario))


def run(scenario, duration=None, trace_every=1, trace=True, e_law=None):
    """Runs the scenario as `mmsim-headless run` does (its Box2D world and
    [push] task included) for duration [s] (default sim.duration). The trace
    keeps every trace_every-th row and the last, as --trace-every does.
    e_law(t, state, ref): your e law inside the guarantees, as in Simulation
    (one robot)."""
    duration = _number("run()", "duration", duration, "s", optional=True)
    trace_every = _whole("run()", "trace_every", trace_every)
    kept = _scenario_of(scenario)
    rows, summary = _core._run(kept._core, duration, trace_every, bool(trace), e_law)
    return Result(rows, json.loads(summary), kept, duration if duration is not None else kept.sim.duration)


def plot(result, ax=None, robot=0):
    """Draws a run as the paper's Fig. 8 (and `run --plot`) on matplotlib
    axes: the mode as a step line over e, m, p, t in the modes' colours,
    ‖J⁺‖ with ρ and ρ', d(q, Fᶜ) with εᵉ and εᵉ', and |align| with εᵐ, εᵐ'
    and δᵖ, the thresholds being those of the result's scenario. ax: None
    (a new figure of four rows sharing t) or a sequence of four Axes. robot:
    which robot of a cooperative run. Returns the four Axes."""
    import matplotlib.pyplot as plt

    if result.trace is None or len(result.trace) == 0:
        raise ValueError("the result has no trace: run it with trace=True")
    names = result.trace.dtype.names
    prefix = f"r{int(robot)}." if f"r{int(robot)}.mode" in names else ""
    if f"{prefix}mode" not in names:
        raise ValueError(f"robot {robot}: the trace has no column {prefix or 'r' + str(robot) + '.'}mode")
    if ax is None:
        _, ax = plt.subplots(4, 1, sharex=True, figsize=(10, 8), gridspec_kw={"height_ratios": (1, 2, 2, 2)})
    ax = list(ax)
    if len(ax) != 4:
        raise ValueError(f"ax: expected four Axes (mode, ‖J⁺‖, d(q, Fᶜ), |align|), got {len(ax)}")
    t = result.trace["t"]
    modes = _core._modes()
    level = {letter: i for i, (letter, _, _) in enumerate(modes)}
    mode = result.trace[f"{prefix}mode"]
    y = _np.array([level[m] for m in mode])
    for i, (letter, name, colour) in enumerate(modes):
        ax[0].plot(t, _np.where(y == i, y, _np.nan), color=colour, lw=2, label=f"{letter}  {name}")
    ax[0].step(t, y, where="post", color="0.6", lw=0.6, zorder=0)
    ax[0].set_yticks(range(len(modes)), [m[0] for m in modes])
    ax[0].set_ylabel("mode")
    # The plots' titles and lines come from the core's one table
    # (src/scene/switching_plots.hpp), as render --plot and the panel draw them.
    plots = _core._switching_plots(result.scenario._core, int(robot)) if result.scenario is not None else \
        [(c, c, []) for c in ("jpinv", "d_feas", "align")]
    for a, (column, title, lines) in zip(ax[1:], plots):
        values = result.trace[f"{prefix}{column}"]
        a.plot(t, _np.abs(values) if column == "align" else values, color="k", lw=1)
        a.set_ylabel(title)
        for value, dashed, reference, label in lines:
            a.axhline(value, color="grey" if reference else "tab:red", ls="--" if dashed else "-", lw=1, label=label)
        if column == "jpinv":
            finite = values[_np.isfinite(values)]
            top = max([float(finite.max()) if len(finite) else 0.0] + [line[0] for line in lines])
            a.set_ylim(0, 1.1 * top if top > 0 else 1)
        if lines:
            a.legend(loc="upper right", fontsize="small")
    if result.duration is not None:
        ax[-1].set_xlim(0, result.duration)
    ax[-1].set_xlabel("t [s]")
    if result.scenario is not None:
        ax[0].set_title(result.scenario.name)
    return ax


class Simulation(_Simulation):
    """One robot, stepped as `mmsim-headless run` steps it.

    Simulation(scenario, e_law=None): e_law(t, state, ref) -> the desired EE
    velocity [m/s] as a length-2 array, in place of the e law's own
    v_ff + k_e (p_ref - p_e). The hybrid controller still wraps it: it is
    saturated to v_e_max, solved with J^+, bounded by (8) and the e-law
    guard, and the switching, m, p and t are unchanged. state has the
    attributes of a Simulation (t, mode, q, pose, ee, J, jpinv, d_feas,
    align) and is valid during the call only; ref is the reference point.
    """

    def __init__(self, scenario, e_law=None):
        super().__init__(_core_of(scenario), e_law)

    @property
    def summary(self):
        """The run's summary so far, as run() gives it (wall_s is 0)."""
        return json.loads(self._summary_json)

    def trace_row(self):
        """The current row of the trace, with run()'s dtype."""
        return self._trace_row()[0]


def render(what, size=(1280, 720), panel=False, panel_sections=None):
    """An H x W x 3 uint8 frame, as `mmsim-headless render` draws it: a
    Scenario at t = 0, or a Simulation now (its trail and ghosts included,
    the camera fitted at t = 0). panel=True draws the window's panel too;
    panel_sections (a list of names, or "switching,joints") draws only
    those sections, each open, as --panel-sections."""
    width, height = _size("render()", size)
    if isinstance(panel_sections, str):
        panel_sections = panel_sections.split(",")
    if panel_sections is not None:
        panel_sections = [str(s) for s in panel_sections]
    if isinstance(what, _Simulation):
        return _core._render_simulation(what, width, height, bool(panel), panel_sections)
    return _core._render_scenario(_core_of(what), width, height, bool(panel), panel_sections)


def animate(what, path, fps=30, size=(640, 360), duration=None, panel=False):
    """Writes a video of a run to path, as `mmsim-headless render --video`
    does (its frames, camera, world and panel): .gif (one palette for the
    clip), .mp4 or .webm by path's extension, through ffmpeg on PATH. what:
    a Scenario, a scenario name, or a Result (its scenario, for its
    duration). duration [s]: default the result's, else sim.duration.
    Returns path. A bad path, size, fps or a missing encoder raises
    InputError before anything is rendered."""
    if isinstance(what, Result):
        if what.scenario is None:
            raise ValueError("animate: this result keeps no scenario")
        scenario, duration = what.scenario, duration if duration is not None else what.duration
    else:
        scenario = what if isinstance(what, Scenario) else Scenario(_core_of(what))
    if duration is None:
        duration = scenario.sim.duration
    width, height = _size("animate()", size)
    fps = _number("animate()", "fps", fps, "frames per second")
    duration = _number("animate()", "duration", duration, "s")
    _core._animate(scenario._core, str(path), width, height, float(fps), float(duration), bool(panel))
    return path


def sweep(scenario, samples=1000, seed=1, threads=0, duration=None, vary=(), margin=None, target_radius=None,
          early_stop=True, compare=None, e_law=None):
    """The rows of `mmsim-headless sweep` (samples, seed, --vary "KEY=LO:HI"
    ranges, margin and target radius as its options; threads=0: every core)
    as a structured array with the CSV's columns. Empty fields (a rejected
    sample's results) are NaN. early_stop=False is --no-early-stop: every
    sample runs to its end (only the steps column differs). compare="KEY=V1,V2"
    is --compare: each sample under every value from the same start (the
    columns sample and KEY, as text, after index); mmsim.compare pairs them.
    e_law(t, state, ref): your e law in every sample, as in Simulation (one
    robot). A Python law holds the interpreter, so the samples then run one
    after another on this thread; a ScenarioWarning says so when threads
    asks for more (docs/performance.md)."""
    if e_law is not None and threads != 1:
        _warnings.warn("sweep(e_law=...): a Python e law runs the samples one after another on one thread "
                       "(docs/performance.md)", ScenarioWarning, stacklevel=2)
    if isinstance(vary, str):
        vary = [vary]
    samples, seed, threads = (_whole("sweep()", n, v) for n, v in (("samples", samples), ("seed", seed),
                                                                  ("threads", threads)))
    duration = _number("sweep()", "duration", duration, "s", optional=True)
    margin = _number("sweep()", "margin", margin, "rad or m", optional=True)
    target_radius = _number("sweep()", "target_radius", target_radius, "m", optional=True)
    columns, types, rows = _core._sweep(_core_of(scenario), samples, seed, threads, duration, list(vary),
                                 margin, target_radius, bool(early_stop), compare, e_law)
    # Each column's type comes with it (core/study/sweep_csv.hpp, csv_column_types).
    fields = []
    for i, (name, kind) in enumerate(zip(columns, types)):
        if kind == "text":
            width = max([1] + [len(r[i]) for r in rows])
            fields.append((name, f"<U{width}"))
        elif kind == "int":
            fields.append((name, "<i8"))
        else:
            fields.append((name, "<f8"))
    out = _np.empty(len(rows), dtype=fields)
    for i, (name, kind) in enumerate(fields):
        values = [r[i] for r in rows]
        if kind == "<f8":
            out[name] = [float(v) if v != "" else _np.nan for v in values]
        elif kind == "<i8":
            out[name] = [int(v) for v in values]
        else:
            out[name] = values
    return out


def _compare_rows(rows):
    flags = [n for n in rows.dtype.names if n.startswith("viol_")]
    sample = rows["sample"] if "sample" in rows.dtype.names else rows["index"]
    out = []
    for i in range(len(rows)):
        t = float(rows["t_converged"][i])
        converged = rows["converged"][i]
        out.append((int(sample[i]), str(rows["status"][i]), bool(converged == converged and converged != 0),
                    t if t == t else 0.0, [bool(rows[f][i] == 1) for f in flags]))
    return out


def compare(rows_a, rows_b=None, labels=("A", "B"), seed=1, resamples=2000):
    """Pairs two sweeps' rows (mmsim.sweep) by sample, as sweep-compare and
    sweep --compare do: a dict with, for "a" and "b", rows, rejected,
    converged, faster and violations; pairs, neither_faster,
    both_converged, the paired differences of t_converged (B - A [s]),
    their median, its bootstrap 95% interval and the CLI's text. One
    argument: the rows of a compare= sweep, each value paired with the
    first (a list of such dicts)."""
    if rows_b is None:
        names = rows_a.dtype.names
        if len(names) < 3 or names[1] != "sample":
            raise ValueError("compare(rows): these rows are not a compare= sweep's; give two sweeps' rows")
        key = names[2]
        values = list(dict.fromkeys(rows_a[key].tolist()))
        if len(values) < 2:
            raise ValueError(f"compare(rows): these rows hold only {key} = {values[0] if values else '(none)'}; "
                             "give the rows of a compare= sweep with two values or more, or two sweeps' rows")
        first = rows_a[rows_a[key] == values[0]]
        return [compare(first, rows_a[rows_a[key] == v], labels=(f"{key} = {values[0]}", f"{key} = {v}"), seed=seed,
                        resamples=resamples) for v in values[1:]]
    return _core._compare(_compare_rows(rows_a), _compare_rows(rows_b), str(labels[0]), str(labels[1]), int(seed),
                          int(resamples))

