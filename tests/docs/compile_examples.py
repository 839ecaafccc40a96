#!/usr/bin/env python3
"""The C++ examples of a doc compile: each ```cpp block preceded by

    <!-- docs-test: edit PATH after "TEXT" -->     (insert after the first line holding TEXT)
    <!-- docs-test: edit PATH replace "TEXT" -->   (replace the first line holding TEXT)

is applied to a scratch copy of PATH (relative to the source tree), and
every edited .cpp, plus each .cpp of src/core that includes an edited header
directly, is compiled with -fsyntax-only against the copies first and the
tree after.

usage: compile_examples.py SOURCE_DIR CXX "INCLUDE_DIRS" DOC.md...
(INCLUDE_DIRS: ';'-separated, as CMake lists them)
"""
import os
import re
import subprocess
import sys
import tempfile
import textwrap

EDIT = re.compile(r'^\s*<!--\s*docs-test:\s*edit\s+(\S+)\s+(after|replace)\s+"(.*)"\s*-->\s*$')
FENCE = re.compile(r"^(\s*)```")


def examples(doc):
    """(path, how, anchor, code) for each marked block of doc."""
    lines = open(doc, encoding="utf-8").read().split("\n")
    out = []
    i = 0
    while i < len(lines):
        m = EDIT.match(lines[i])
        if not m:
            i += 1
            continue
        j = i + 1
        while j < len(lines) and not lines[j].strip():
            j += 1
        if j >= len(lines) or not FENCE.match(lines[j]):
            sys.exit(f"{doc}:{i + 1}: a docs-test edit must be followed by a ``` block")
        k = j + 1
        while k < len(lines) and not FENCE.match(lines[k]):
            k += 1
        code = textwrap.dedent("\n".join(lines[j + 1:k]))
        out.append((m.group(1), m.group(2), m.group(3), code, f"{doc}:{i + 1}"))
        i = k + 1
    return out


def apply(text, how, anchor, code, where):
    lines = text.split("\n")
    for n, line in enumerate(lines):
        if anchor in line:
            indent = line[: len(line) - len(line.lstrip())]
            block = [indent + c if c else c for c in code.split("\n")]
            if how == "after":
                return "\n".join(lines[: n + 1] + block + lines[n + 1:])
            return "\n".join(lines[:n] + block + lines[n + 1:])
    sys.exit(f"{where}: no line holds \"{anchor}\": the doc's anchor is stale")


def main():
    source, cxx, includes = sys.argv[1], sys.argv[2], [d for d in sys.argv[3].split(";") if d]
    docs = sys.argv[4:]
    edits = [e for d in docs for e in examples(d)]
    if not edits:
        sys.exit("no docs-test edit found: the check would check nothing")
    with tempfile.TemporaryDirectory() as scratch:
        edited = {}
        for path, how, anchor, code, where in edits:
            text = edited.get(path) or open(os.path.join(source, path), encoding="utf-8").read()
            edited[path] = apply(text, how, anchor, code, where)
        overlay = os.path.join(scratch, "src")
        for path, text in edited.items():
            # Files of src/ are included as "core/...": the overlay mirrors src/.
            rel = os.path.relpath(path, "src")
            dest = os.path.join(overlay, rel)
            os.makedirs(os.path.dirname(dest), exist_ok=True)
            open(dest, "w", encoding="utf-8").write(text)
        units = {p for p in edited if p.endswith(".cpp")}
        headers = [os.path.relpath(p, "src") for p in edited if p.endswith(".hpp")]
        # The core knows only Eigen and toml++ (docs/architecture.md), so its
        # files compile with those alone.
        for root, _, files in os.walk(os.path.join(source, "src", "core")):
            for f in files:
                full = os.path.join(root, f)
                rel = os.path.relpath(full, source)
                if f.endswith(".cpp") and rel not in units:
                    text = open(full, encoding="utf-8").read()
                    if any(f'#include "{h}"' in text for h in headers):
                        units.add(rel)
        failed = 0
        for unit in sorted(units):
            path = os.path.join(overlay, os.path.relpath(unit, "src")) if unit in edited else os.path.join(source, unit)
            cmd = [cxx, "-std=c++20", "-fsyntax-only", "-I", overlay, "-I", os.path.join(source, "src")]
            for d in includes:
                cmd += ["-isystem", d]
            r = subprocess.run(cmd + [path], capture_output=True, text=True)
            status = "ok" if r.returncode == 0 else "FAILED"
            print(f"{unit}: {status}")
            if r.returncode != 0:
                failed += 1
                print(r.stderr[-4000:])
        print(f"{len(edits)} edits, {len(units)} files compiled, {failed} failed")
        sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
