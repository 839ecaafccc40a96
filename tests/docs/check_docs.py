#!/usr/bin/python3
"""Checks the documentation: README.md and docs/*.md.

    check_docs.py links SOURCE_DIR
    check_docs.py commands SOURCE_DIR HEADLESS_BIN [MMSIM_BIN]

links: every relative link and image resolves to a file of the tree, and a
link's #anchor to a heading of the file it names (GitHub's anchors); the
README links to every file in docs/ and is at most 200 lines. A link to a
file that another change is still to add may be listed in
tests/docs/pending_links.txt.

commands: every line of a fenced ```sh block that starts with `mmsim` or
`build/` is run with /bin/sh and must exit as documented: 0, or N when the
line ends with a comment `# exit N`. A block right after the line
`<!-- docs-test: skip (REASON) -->` is not run (the window, a cluster job).
The lines of one file run in order in one temporary directory, so a line
may use what an earlier one wrote; there `build/mmsim-headless` and a bare
`mmsim-headless` are the built program, and `assets` is the source tree's.
Nothing is written into the source tree.

Exits 1 with one line per failure, 0 otherwise.
"""
import os
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile

LINK = re.compile(r"!?\[(?:[^\]\[]|\[[^\]]*\])*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")
FENCE = re.compile(r"^(\s*)(```+|~~~+)\s*([^\s`]*)")
SKIP = re.compile(r"^<!--\s*docs-test:\s*skip\b.*-->\s*$")
EXIT = re.compile(r"#\s*exit\s+(\d+)\b")
HEADING = re.compile(r"^(#{1,6})\s+(.*?)\s*#*\s*$")
README_MAX_LINES = 200


def doc_files(root):
    return [root / "README.md"] + sorted((root / "docs").glob("*.md"))


def blocks(text):
    """(is_code, info, first_line_number, lines, skip) for each part of the file."""
    out = []
    lines = text.split("\n")
    i = 0
    prose = []
    prose_start = 1
    while i < len(lines):
        m = FENCE.match(lines[i])
        if not m:
            prose.append(lines[i])
            i += 1
            continue
        previous = next((l for l in reversed(prose) if l.strip()), "")
        out.append((False, "", prose_start, prose, False))
        fence = m.group(2)
        info = m.group(3)
        start = i + 2
        body = []
        i += 1
        while i < len(lines) and not lines[i].strip().startswith(fence):
            body.append(lines[i])
            i += 1
        out.append((True, info, start, body, bool(SKIP.match(previous.strip()))))
        i += 1
        prose = []
        prose_start = i + 1
    out.append((False, "", prose_start, prose, False))
    return out


def slug(heading):
    """The anchor GitHub gives a heading."""
    text = re.sub(r"`([^`]*)`", r"\1", heading)
    text = re.sub(r"!?\[([^\]]*)\]\([^)]*\)", r"\1", text)
    text = text.strip().lower()
    text = "".join(c for c in text if c.isalnum() or c in " -_")
    return text.replace(" ", "-")


def anchors(path):
    seen = {}
    result = set()
    for is_code, _, _, lines, _ in blocks(path.read_text(encoding="utf-8")):
        if is_code:
            continue
        for line in lines:
            m = HEADING.match(line)
            if not m:
                continue
            base = slug(m.group(2))
            n = seen.get(base, 0)
            seen[base] = n + 1
            result.add(base if n == 0 else f"{base}-{n}")
    return result


def pending(root):
    path = root / "tests" / "docs" / "pending_links.txt"
    if not path.exists():
        return set()
    entries = set()
    for line in path.read_text(encoding="utf-8").splitlines():
        line = line.split("#", 1)[0].strip()
        if line:
            entries.add(line)
    return entries


def check_links(root):
    failures = []
    allowed = pending(root)
    used = set()
    linked_from_readme = set()
    for f in doc_files(root):
        rel = f.relative_to(root)
        for is_code, _, start, lines, _ in blocks(f.read_text(encoding="utf-8")):
            if is_code:
                continue
            for k, line in enumerate(lines):
                for m in LINK.finditer(re.sub(r"`[^`]*`", "", line)):
                    target = m.group(1)
                    where = f"{rel}:{start + k}"
                    if re.match(r"^[a-z][a-z0-9+.-]*:", target):
                        continue  # https:, mailto:
                    path_part, _, anchor = target.partition("#")
                    dest = (f.parent / path_part).resolve() if path_part else f.resolve()
                    try:
                        dest_rel = dest.relative_to(root.resolve()).as_posix()
                    except ValueError:
                        failures.append(f"{where}: link '{target}' leaves the source tree")
                        continue
                    if f.name == "README.md":
                        linked_from_readme.add(dest_rel)
                    if not dest.exists():
                        if dest_rel in allowed:
                            used.add(dest_rel)
                            continue
                        failures.append(f"{where}: link '{target}': no file {dest_rel}")
                        continue
                    if anchor and dest.suffix == ".md" and anchor not in anchors(dest):
                        failures.append(f"{where}: link '{target}': {dest_rel} has no heading with anchor #{anchor}")
    for entry in sorted(allowed - used):
        failures.append(f"tests/docs/pending_links.txt: '{entry}' is no longer linked, or exists now: remove it")
    for d in sorted((root / "docs").glob("*.md")):
        if d.relative_to(root).as_posix() not in linked_from_readme:
            failures.append(f"README.md: does not link to {d.relative_to(root).as_posix()}")
    n = len((root / "README.md").read_text(encoding="utf-8").splitlines())
    if n > README_MAX_LINES:
        failures.append(f"README.md: {n} lines, at most {README_MAX_LINES}: move the detail into docs/")
    return failures


def commands(text):
    """(line_number, command, expected_exit) of every runnable line."""
    out = []
    for is_code, info, start, lines, skip in blocks(text):
        if not is_code or info != "sh" or skip:
            continue
        k = 0
        while k < len(lines):
            number = start + k
            line = lines[k]
            while line.endswith("\\") and k + 1 < len(lines):
                k += 1
                line = line[:-1] + " " + lines[k].strip()
            k += 1
            command = line.strip()
            if not (command.startswith("mmsim") or command.startswith("build/")):
                continue
            m = EXIT.search(command)
            out.append((number, command, int(m.group(1)) if m else 0))
    return out


def check_commands(root, headless, mmsim):
    failures = []
    count = 0
    bin_dir = tempfile.mkdtemp(prefix="mmsim-docs-bin-")
    try:
        programs = {"mmsim-headless": headless}
        if mmsim:
            programs["mmsim"] = mmsim
        for name, path in programs.items():
            os.symlink(os.path.abspath(path), os.path.join(bin_dir, name))
        env = dict(os.environ)
        env["PATH"] = bin_dir + os.pathsep + env.get("PATH", "")
        env.pop("DISPLAY", None)  # the window is never opened here
        for f in doc_files(root):
            rel = f.relative_to(root)
            listed = commands(f.read_text(encoding="utf-8"))
            if not listed:
                continue
            work = tempfile.mkdtemp(prefix="mmsim-docs-run-")
            try:
                os.symlink(bin_dir, os.path.join(work, "build"))
                os.symlink(root / "assets", os.path.join(work, "assets"))
                for number, command, expected in listed:
                    count += 1
                    r = subprocess.run(["/bin/sh", "-c", command], cwd=work, env=env, capture_output=True, text=True,
                                       errors="replace")
                    status = "ok" if r.returncode == expected else "FAILED"
                    print(f"{status}: {rel}:{number}: exit {r.returncode} (documented {expected}): {command}")
                    if r.returncode != expected:
                        tail = "\n    ".join((r.stderr or r.stdout).strip().splitlines()[-5:])
                        failures.append(f"{rel}:{number}: '{command}' exited {r.returncode}, documented {expected}"
                                        + (f"\n    {tail}" if tail else ""))
            finally:
                shutil.rmtree(work, ignore_errors=True)
    finally:
        shutil.rmtree(bin_dir, ignore_errors=True)
    if count == 0:
        failures.append("no command found in any ```sh block: the parser is broken")
    return failures


def main(argv):
    if len(argv) < 3 or argv[1] not in ("links", "commands") or (argv[1] == "commands" and len(argv) < 4):
        print(__doc__.strip().split("\n\n")[1], file=sys.stderr)
        return 2
    root = pathlib.Path(argv[2]).resolve()
    if not (root / "README.md").is_file():
        print(f"check_docs: no README.md in {root}", file=sys.stderr)
        return 2
    if argv[1] == "links":
        failures = check_links(root)
    else:
        headless = argv[3]
        mmsim = argv[4] if len(argv) > 4 else None
        for p in [headless] + ([mmsim] if mmsim else []):
            if not os.access(p, os.X_OK):
                print(f"check_docs: '{p}' is not an executable program", file=sys.stderr)
                return 2
        failures = check_commands(root, headless, mmsim)
    for failure in failures:
        print(failure)
    if failures:
        print(f"check_docs {argv[1]}: {len(failures)} failure(s)")
        return 1
    print(f"check_docs {argv[1]}: all good")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
