"""The package's type stubs (python/finepack/__init__.pyi) are those that
scripts/make_stubs.py writes from the module as built: current, and every
public name of the package in them."""

import importlib.util
import pathlib

import finepack

ROOT = pathlib.Path(__file__).resolve().parents[2]


def make_stubs():
    spec = importlib.util.spec_from_file_location("make_stubs", ROOT / "scripts" / "make_stubs.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_stubs_are_current():
    written = (ROOT / "python" / "finepack" / "__init__.pyi").read_text()
    assert make_stubs().stubs() == written, "run scripts/make_stubs.py"


def test_every_public_name_has_a_stub_and_a_docstring():
    written = (ROOT / "python" / "finepack" / "__init__.pyi").read_text()
    for name in finepack.__all__:
        assert f"{name}" in written, name
    for cls in (finepack.Simulation, finepack.Case):
        for name in dir(cls):
            if name.startswith("_"):
                continue
            assert f"def {name}(" in written, f"{cls.__name__}.{name}"
            assert (getattr(cls, name).__doc__ or "").strip(), f"{cls.__name__}.{name}: no docstring"
    assert (ROOT / "python" / "finepack" / "py.typed").exists()
