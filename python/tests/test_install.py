"""`cmake --install` puts a package that Debian's python3 imports from PREFIX/lib/python3.X/dist-packages
(the documented PYTHONPATH for a prefix off sys.path), finding the library through its RPATH, with its
stubs; and it gives the build tree's numbers."""

import json
import os
import pathlib
import subprocess
import sys

import pytest

import zmpkit
from conftest import sample

BUILD_DIR = os.environ.get("ZMPKIT_BUILD_DIR")
CMAKE = os.environ.get("ZMPKIT_CMAKE", "cmake")


@pytest.fixture(scope="module")
def prefix(tmp_path_factory):
    assert BUILD_DIR, "ZMPKIT_BUILD_DIR names the build tree (set by ctest)"
    prefix = tmp_path_factory.mktemp("prefix")
    subprocess.run([CMAKE, "--install", BUILD_DIR, "--prefix", str(prefix)], check=True, capture_output=True)
    return prefix


def test_installed_package_imports_and_agrees(prefix):
    site = prefix / "lib" / f"python{sys.version_info.major}.{sys.version_info.minor}" / "dist-packages"
    for name in ["__init__.py", "__init__.pyi", "_zmpkit.pyi", "py.typed"]:
        assert (site / "zmpkit" / name).exists(), name
    code = ("import json, sys, zmpkit; a = zmpkit.analyze(zmpkit.import_trial(sys.argv[1]));"
            "print(zmpkit.__file__); print(json.dumps(a.metrics))")
    # A clean environment: nothing from the build tree on PYTHONPATH or LD_LIBRARY_PATH.
    env = {"PATH": "/usr/bin:/bin", "PYTHONPATH": str(site)}
    out = subprocess.run(["/usr/bin/python3", "-c", code, str(sample("sway"))], env=env, cwd=prefix,
                         capture_output=True, text=True, check=True).stdout.splitlines()
    assert pathlib.Path(out[0]).is_relative_to(site)
    assert json.loads(out[1]) == zmpkit.analyze(zmpkit.import_trial(sample("sway"))).metrics
