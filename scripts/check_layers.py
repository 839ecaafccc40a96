#!/usr/bin/env python3
"""Checks that no #include runs up a layer.

    scripts/check_layers.py [ROOT]

The layers, from the bottom up (docs/architecture.md):
  src/core/util < model < path < control < spec < sim < io < study
  src/world, src/cli                    on the core
  src/scene                             on the core, and core/spec/world_snapshot.hpp (plain data)
  src/render, src/ui                    on the core and the scene
  src/offscreen                         on the core, the scene and the renderer
  src/frame (a render's frames, panel)  on the core, the world, the scene, the renderer and the panel
  src/app (the window), headless/       on any of the above, not on each other
  python/ (the Python module)           on any of the above but the window

Prints one line per include that breaks a rule (file:line, the include,
the rule) and exits 1 if there is any; exits 0 otherwise.
"""
import pathlib
import re
import sys

CORE = ["util", "model", "path", "control", "spec", "sim", "io", "study"]
# What each layer outside the core may include, besides the core and itself.
OUTER = {
    "world": set(),
    "cli": set(),
    "scene": {"core/spec/world_snapshot.hpp"},
    "render": {"scene"},
    "ui": {"scene", "render"},
    "offscreen": {"scene", "render"},
    "frame": {"world", "scene", "render", "ui"},
    "app": {"world", "scene", "render", "ui", "cli", "offscreen"},
    "headless": {"world", "scene", "render", "ui", "cli", "offscreen", "frame"},
    "python": {"world", "scene", "render", "ui", "cli", "offscreen", "frame"},
}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def layer_of(path):
    """The layer of a source file, as 'core/NAME' or an outer layer's name."""
    parts = path.parts
    if parts[0] in ("headless", "python"):
        return parts[0]
    if parts[0] == "src" and len(parts) > 2:
        if parts[1] == "core" and len(parts) > 3:
            return "core/" + parts[2]
        return parts[1]
    return None


def target_layer(include, own):
    """The layer an include names; a bare file name is the including folder's."""
    parts = include.split("/")
    if len(parts) == 1:
        return own
    if parts[0] == "core" and len(parts) > 2:
        return "core/" + parts[1]
    return parts[0]


def allowed(own, target, include):
    if target == own:
        return True, ""
    if own.startswith("core/"):
        if not target.startswith("core/"):
            return False, "the core includes nothing outside src/core"
        if CORE.index(target[5:]) > CORE.index(own[5:]):
            return False, f"{own} is below {target}"
        return True, ""
    if target.startswith("core/"):
        return True, ""
    ok = OUTER.get(own, set())
    if target in ok or include in ok:
        return True, ""
    return False, f"{own} may include only the core" + (", " + ", ".join(sorted(ok)) if ok else "")


def check(root):
    broken = []
    files = sorted(p for d in ("src", "headless", "python") for p in (root / d).rglob("*") if p.suffix in (".hpp", ".cpp", ".h"))
    for f in files:
        rel = f.relative_to(root)
        own = layer_of(rel)
        if own is None:
            continue
        for n, line in enumerate(f.read_text(errors="replace").splitlines(), 1):
            m = INCLUDE.match(line)
            if not m:
                continue
            include = m.group(1)
            target = target_layer(include, own)
            if target not in OUTER and not target.startswith("core/") and target != own:
                continue  # a third-party header in quotes (imgui_impl_*.h)
            if target.startswith("core/") and target[5:] not in CORE:
                broken.append(f"{rel}:{n}: #include \"{include}\": no such core layer")
                continue
            ok, rule = allowed(own, target, include)
            if not ok:
                broken.append(f"{rel}:{n}: #include \"{include}\": {rule}")
    return broken


def main():
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parent.parent)
    broken = check(root)
    for b in broken:
        print(b)
    if broken:
        print(f"check_layers: {len(broken)} include(s) run up a layer")
        return 1
    print("check_layers: every include runs down a layer or stays in its own")
    return 0


if __name__ == "__main__":
    sys.exit(main())
