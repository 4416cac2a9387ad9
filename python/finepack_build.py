"""The package's build backend (PEP 517, PEP 660), in the standard library
alone, so that `pip install ./python` and `pip install -e ./python` work
without a network: it builds the module with the project's CMake build
and packs what that build put in <build>/python/finepack into a wheel.

The CMake build is FINEPACK_BUILD_DIR when set, else the repository's
build/ (configured here, Release, when it has no CMakeCache.txt yet), for
the interpreter that runs pip. An editable install is a .pth file naming
<build>/python: `cmake --build build` refreshes it, the .py files included.
"""

import base64
import csv
import hashlib
import io
import os
import pathlib
import re
import subprocess
import sys
import sysconfig
import zipfile

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent
NAME = "finepack"


def _version():
    text = (ROOT / "CMakeLists.txt").read_text()
    return re.search(r"project\(finepack VERSION ([0-9.]+)", text)[1]


def _tag():
    interpreter = f"cp{sys.version_info.major}{sys.version_info.minor}"
    platform = sysconfig.get_platform().replace("-", "_").replace(".", "_")
    return f"{interpreter}-{interpreter}-{platform}"


def _metadata():
    return (f"Metadata-Version: 2.1\nName: {NAME}\nVersion: {_version()}\n"
            "Summary: DEM packing of fine cohesive powders, with the Hamaker van der Waals force\n"
            "Requires-Python: >=3.9\nRequires-Dist: numpy\n")


def _dist_info():
    return f"{NAME}-{_version()}.dist-info"


def _build_dir():
    return pathlib.Path(os.environ.get("FINEPACK_BUILD_DIR", ROOT / "build")).resolve()


def _cmake_build():
    """Builds the module; returns <build>/python."""
    build = _build_dir()
    if not (build / "CMakeCache.txt").exists():
        subprocess.run(["cmake", "-S", str(ROOT), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release",
                        f"-DPython_EXECUTABLE={sys.executable}"], check=True,
                       stdout=sys.stderr)
    jobs = str(os.cpu_count() or 1)
    subprocess.run(["cmake", "--build", str(build), "--target", "_finepack", "-j", jobs],
                   check=True, stdout=sys.stderr)
    package = build / "python" / NAME
    if not list(package.glob("_finepack*.so")):
        raise RuntimeError(f"the CMake build in {build} made no Python module: is pybind11-dev "
                           "installed, and FINEPACK_PYTHON on?")
    return build / "python"


def _wheel(wheel_directory, files):
    """Writes a wheel of `files` ({name in the wheel: bytes}); returns its name."""
    info = _dist_info()
    files = dict(files)
    files[f"{info}/METADATA"] = _metadata().encode()
    files[f"{info}/WHEEL"] = (f"Wheel-Version: 1.0\nGenerator: finepack_build\n"
                              f"Root-Is-Purelib: false\nTag: {_tag()}\n").encode()
    record = io.StringIO()
    writer = csv.writer(record, lineterminator="\n")
    for name, data in files.items():
        digest = base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()
        writer.writerow([name, f"sha256={digest}", len(data)])
    writer.writerow([f"{info}/RECORD", "", ""])
    files[f"{info}/RECORD"] = record.getvalue().encode()
    wheel = f"{NAME}-{_version()}-{_tag()}.whl"
    with zipfile.ZipFile(pathlib.Path(wheel_directory) / wheel, "w", zipfile.ZIP_DEFLATED) as z:
        for name, data in files.items():
            z.writestr(name, data)
    return wheel


def _write_metadata(metadata_directory):
    info = pathlib.Path(metadata_directory) / _dist_info()
    info.mkdir(parents=True, exist_ok=True)
    (info / "METADATA").write_text(_metadata())
    return _dist_info()


def get_requires_for_build_wheel(config_settings=None):
    return []


def get_requires_for_build_editable(config_settings=None):
    return []


def prepare_metadata_for_build_wheel(metadata_directory, config_settings=None):
    return _write_metadata(metadata_directory)


def prepare_metadata_for_build_editable(metadata_directory, config_settings=None):
    return _write_metadata(metadata_directory)


def build_wheel(wheel_directory, config_settings=None, metadata_directory=None):
    package = _cmake_build() / NAME
    files = {f"{NAME}/{f.name}": f.read_bytes() for f in sorted(package.iterdir())
             if f.is_file() and (f.suffix in (".py", ".pyi", ".so") or f.name == "py.typed")}
    return _wheel(wheel_directory, files)


def build_editable(wheel_directory, config_settings=None, metadata_directory=None):
    where = _cmake_build()
    return _wheel(wheel_directory, {f"{NAME}.pth": f"{where}\n".encode()})
