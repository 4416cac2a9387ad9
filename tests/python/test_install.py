"""`pip install ./python` into a virtual environment (with Debian's system
packages, offline: --no-index) gives a package that imports and names the
same build; `pip install -e` too."""

import os
import pathlib
import subprocess
import venv

import pytest

import finepack

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.mark.parametrize("editable", [False, True])
def test_pip_installs_the_package_into_a_virtual_environment(tmp_path, editable):
    try:
        venv.create(tmp_path / "v", system_site_packages=True, with_pip=True)
    except (subprocess.CalledProcessError, OSError) as e:
        pytest.skip(f"no venv with pip here (python3-venv): {e}")
    python = tmp_path / "v" / "bin" / "python"
    # The build this test runs against: <build>/python/finepack/__init__.py.
    build = pathlib.Path(finepack.__file__).resolve().parents[2]
    env = dict(os.environ, FINEPACK_BUILD_DIR=str(build))
    env.pop("PYTHONPATH", None)  # the venv must find its own install
    target = ["-e", str(ROOT / "python")] if editable else [str(ROOT / "python")]
    done = subprocess.run([python, "-m", "pip", "install", "--no-index", "-q", *target],
                          env=env, capture_output=True, text=True, cwd=tmp_path)
    assert done.returncode == 0, done.stdout + done.stderr
    check = subprocess.run([python, "-c", "import finepack; print(finepack.__version__); "
                            "print(finepack.__file__)"], env=env, capture_output=True, text=True,
                           cwd=tmp_path)
    assert check.returncode == 0, check.stderr
    version, where = check.stdout.split()
    assert version == finepack.__version__
    inside = pathlib.Path(where).resolve().is_relative_to((tmp_path / "v").resolve())
    assert inside != editable, where  # a copy in the venv, or the build's own files
