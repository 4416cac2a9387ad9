#!/usr/bin/python3
"""Writes python/finepack/__init__.pyi, the type stubs of the finepack
package, from the built module: every public class, method, property and
function with its signature (the binding's types where pybind11 gives
them; the Python layer's parameters as they are written) and the first
line of its docstring. pybind11-stubgen is not in Debian; this is the
project's own, small.

Usage: PYTHONPATH=build/python scripts/make_stubs.py [--check]
  --check  exit 1 when the file differs from what would be written
           (tests/python/test_stubs.py runs it)
"""
import argparse
import inspect
import pathlib
import re
import sys

import finepack

OUT = pathlib.Path(__file__).resolve().parents[1] / "python" / "finepack" / "__init__.pyi"

HEADER = '''# Type stubs of the finepack package, written by scripts/make_stubs.py from
# the built module: run it again after changing the binding or the package
# (tests/python/test_stubs.py checks that this file is current).
import os
from typing import Any, Callable, Dict, List, Optional, Tuple, Union

import numpy as np

__version__: str
build_info: Dict[str, str]
CONTACT_DTYPE: np.dtype

class ConfigError(ValueError): ...
class NumericalFailure(RuntimeError): ...
class CheckpointError(ValueError): ...
'''

# pybind11's spelling of a type -> the stub's.
TYPES = [
    (r"numpy\.ndarray(\[[^\]]*\])?", "np.ndarray"),
    (r"finepack\._finepack\._Simulation", "Simulation"),
    (r"finepack\._finepack\.", ""),
    (r"\bobject\b", "Any"),
    (r"\bdict\b", "Dict[str, Any]"),
    (r"\blist\b", "List[Any]"),
]


def stub_type(text):
    for pattern, replacement in TYPES:
        text = re.sub(pattern, replacement, text)
    return text


def summary(doc):
    """The first paragraph of a docstring (pybind11's signature lines left
    out), on one line, as a stub's docstring."""
    lines = [line.strip() for line in (doc or "").splitlines()]
    lines = [line for line in lines if not re.match(r"^\w*\(.*\)( -> .*)?$", line)]
    while lines and not lines[0]:
        lines.pop(0)
    paragraph = lines[:lines.index("")] if "" in lines else lines
    return " ".join(paragraph).replace('"""', "'").replace("\\", "\\\\")


def bound_signature(name, doc, static=False):
    """`name(self, a: int, ...) -> T` from a pybind11 docstring's first line."""
    first = (doc or "").splitlines()[0] if doc else ""
    m = re.match(rf"^{re.escape(name)}\((.*)\)(?: -> (.*))?$", first)
    if not m:
        return "(self, *args: Any, **kwargs: Any) -> Any"
    params = []
    for k, p in enumerate(split_params(m[1])):
        if k == 0 and not static and p.startswith("self"):
            params.append("self")
            continue
        params.append(stub_type(p))
    ret = stub_type(m[2]) if m[2] else "Any"
    return f"({', '.join(params)}) -> {ret}"


def split_params(text):
    """Splits at commas outside brackets."""
    out, depth, cur = [], 0, ""
    for ch in text:
        if ch in "[(":
            depth += 1
        elif ch in "])":
            depth -= 1
        if ch == "," and depth == 0:
            out.append(cur.strip())
            cur = ""
        else:
            cur += ch
    if cur.strip():
        out.append(cur.strip())
    return out


def python_signature(func):
    return str(inspect.signature(func)).replace("'", '"') + " -> Any" \
        if inspect.signature(func).return_annotation is inspect.Signature.empty \
        else str(inspect.signature(func))


def member_lines(cls, name, attr):
    doc = summary(getattr(attr, "__doc__", None))
    body = f'\n        """{doc}"""' if doc else " ..."
    if isinstance(attr, property):
        fget = attr.fget
        first = (getattr(fget, "__doc__", "") or "").splitlines()
        m = re.match(r"^\(.*\) -> (.*)$", first[0]) if first else None
        ret = stub_type(m[1]) if m else "Any"
        return ["    @property", f"    def {name}(self) -> {ret}:{body}"]
    if isinstance(attr, (staticmethod, classmethod)):
        kind = "staticmethod" if isinstance(attr, staticmethod) else "classmethod"
        func = attr.__func__
        if inspect.isfunction(func):
            sig = python_signature(func)
        else:
            sig = bound_signature(name, func.__doc__, static=True)
        return [f"    @{kind}", f"    def {name}{sig}:{body}"]
    if inspect.isfunction(attr):
        return [f"    def {name}{python_signature(attr)}:{body}"]
    return [f"    def {name}{bound_signature(name, attr.__doc__)}:{body}"]


def class_lines(cls, public_name):
    lines = [f"class {public_name}:"]
    doc = summary(cls.__doc__)
    if doc:
        lines.append(f'    """{doc}"""')
    names = set()
    for klass in cls.__mro__:
        if klass is object:
            continue
        names.update(klass.__dict__)
    for name in sorted(names):
        if name.startswith("_") and name not in ("__init__", "__len__"):
            continue
        attr = next(k.__dict__[name] for k in cls.__mro__ if name in k.__dict__)
        if name == "__init__" and not inspect.isfunction(attr):
            continue  # Case: made by load_case, Case.default, Case.from_dict
        lines += member_lines(cls, name, attr)
    return lines


def stubs():
    lines = [HEADER]
    lines += class_lines(finepack.Case, "Case") + [""]
    lines += class_lines(finepack.Simulation, "Simulation") + [""]
    for name in ("load_case", "analyze"):
        func = getattr(finepack, name)
        doc = summary(func.__doc__)
        lines.append(f"def {name}{python_signature(func)}:\n    \"\"\"{doc}\"\"\"")
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--check", action="store_true")
    args = parser.parse_args()
    text = stubs()
    if args.check:
        if not OUT.exists() or OUT.read_text() != text:
            print(f"{OUT} is not current: run scripts/make_stubs.py", file=sys.stderr)
            sys.exit(1)
        return
    OUT.write_text(text)
    print(f"wrote {OUT}")


if __name__ == "__main__":
    main()
