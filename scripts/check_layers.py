#!/usr/bin/env python3
"""Fails when a source file includes a folder above its own layer.

The layers are the list in docs/ARCHITECTURE.md ("## Layers"), top first:
each folder of src/ may include its own folder and those listed below it,
never one above. python/src (the module's bindings) sits beside app: it may
include every folder of src/ but app.

Usage: scripts/check_layers.py [REPO_ROOT]   (default: this script's repository)
Exit status 0 when every include keeps to the layers, 1 otherwise (each
offending line printed as FILE:LINE: message).
"""
import pathlib
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s+"([a-z_0-9]+)/')


def layers(architecture: pathlib.Path) -> list[str]:
    """The folders of the '## Layers' block, top first."""
    text = architecture.read_text()
    section = text.split("## Layers", 1)
    if len(section) < 2:
        raise SystemExit(f"{architecture}: no '## Layers' section")
    order, in_block = [], False
    for line in section[1].splitlines():
        if line.startswith("## "):
            break
        if line.startswith("    ") and line.strip():
            in_block = True
            first = line.split()[0]
            # Continuation lines of a folder's description are indented further.
            if not line.startswith("     "):
                order.append(first)
        elif in_block and not line.strip():
            continue
    if not order:
        raise SystemExit(f"{architecture}: the '## Layers' block lists no folders")
    return order


def check(root: pathlib.Path) -> list[str]:
    order = layers(root / "docs" / "ARCHITECTURE.md")
    rank = {name: k for k, name in enumerate(order)}
    problems = []
    src = root / "src"
    for folder in sorted(p for p in src.iterdir() if p.is_dir()):
        if folder.name not in rank:
            problems.append(f"{folder}: folder not in docs/ARCHITECTURE.md's layers")
    sources = [(f, f.relative_to(src).parts[0]) for f in sorted(src.rglob("*.[ch]pp"))]
    sources += [(f, "python") for f in sorted((root / "python" / "src").rglob("*.[ch]pp"))]
    for path, own in sources:
        for number, line in enumerate(path.read_text().splitlines(), start=1):
            m = INCLUDE.match(line)
            if not m or m.group(1) not in rank:
                continue
            target = m.group(1)
            if own == "python":
                above = target == "app"
            elif own in rank:
                above = rank[target] < rank[own]
            else:
                continue  # reported above
            if above:
                problems.append(
                    f"{path.relative_to(root)}:{number}: {own}/ includes {target}/, a layer above it")
    return problems


def main() -> int:
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).parent.parent)
    problems = check(root.resolve())
    for p in problems:
        print(p)
    if problems:
        print(f"check_layers: {len(problems)} include(s) against docs/ARCHITECTURE.md's layers",
              file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
