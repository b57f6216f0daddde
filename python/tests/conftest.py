"""Shared fixtures of the Python module's tests: the project's folders, the CLI, the sample trials.

ctest runs these with PYTHONPATH at the build's python/ folder, ZMPKIT_CLI the built `zmpkit` and
ZMPKIT_SOURCE_DIR the checkout (python/tests/CMakeLists.txt); run by hand, the defaults below
assume build/release.
"""

import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("ZMPKIT_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
CLI = pathlib.Path(os.environ.get("ZMPKIT_CLI", SOURCE_DIR / "build/release/cli/zmpkit"))
SAMPLE_TRIALS = ["walk4-stabilized", "walk4-open", "walk8-push", "sway"]


def sample(name):
    return SOURCE_DIR / "samples" / "trials" / name


def run_cli(*args, check=True):
    """Runs the built zmpkit with args; returns the CompletedProcess (text)."""
    assert CLI.exists(), f"the zmpkit CLI is not built at {CLI}"
    return subprocess.run([str(CLI), *map(str, args)], capture_output=True, text=True, check=check)


@pytest.fixture(scope="session")
def source_dir():
    return SOURCE_DIR


@pytest.fixture(scope="session")
def walk4():
    import zmpkit
    return zmpkit.import_trial(sample("walk4-stabilized"))
