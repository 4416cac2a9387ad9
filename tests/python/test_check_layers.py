"""scripts/check_layers.py: the repository keeps to docs/ARCHITECTURE.md's
layers, and the check fails on a tree where a lower folder includes a
higher one."""

import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]
SCRIPT = ROOT / "scripts" / "check_layers.py"

ARCHITECTURE = """# Architecture

## Layers

    app          the command line
    engine       the force field,
                 and Simulation
    laws         every law

## The main loop
"""


def run(root):
    return subprocess.run([sys.executable, str(SCRIPT), str(root)], capture_output=True, text=True)


def tree(tmp_path, law_include):
    (tmp_path / "docs").mkdir()
    (tmp_path / "docs" / "ARCHITECTURE.md").write_text(ARCHITECTURE)
    for folder in ("app", "engine", "laws"):
        (tmp_path / "src" / folder).mkdir(parents=True)
    (tmp_path / "python" / "src").mkdir(parents=True)
    (tmp_path / "src" / "app" / "main.cpp").write_text('#include "engine/field.hpp"\n')
    (tmp_path / "src" / "engine" / "field.hpp").write_text('#include "laws/hertz.hpp"\n')
    (tmp_path / "src" / "laws" / "hertz.hpp").write_text(law_include)
    return tmp_path


def test_the_repository_keeps_its_layers():
    done = run(ROOT)
    assert done.returncode == 0, done.stdout + done.stderr


def test_an_include_of_a_higher_layer_fails(tmp_path):
    done = run(tree(tmp_path, '#pragma once\n#include "engine/field.hpp"\n'))
    assert done.returncode == 1
    assert "src/laws/hertz.hpp:2: laws/ includes engine/" in done.stdout


def test_includes_downward_pass(tmp_path):
    assert run(tree(tmp_path, "#pragma once\n#include <cmath>\n")).returncode == 0


def test_a_folder_missing_from_the_layers_fails(tmp_path):
    root = tree(tmp_path, "#pragma once\n")
    (root / "src" / "stray").mkdir()
    done = run(root)
    assert done.returncode == 1 and "stray" in done.stdout
