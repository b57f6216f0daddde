"""docs/python.md's worked example runs as written (in a scratch folder that sees the samples), draws its
figure, and its per-step statistic agrees with the analysis' own per-phase comparison when pooled."""

import contextlib
import io
import os
import re

import numpy as np
import pytest

from conftest import SOURCE_DIR


def example_code():
    text = (SOURCE_DIR / "docs" / "python.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", text, flags=re.S)
    assert len(blocks) == 1, "docs/python.md should hold one python block: the worked example"
    return blocks[0]


@pytest.fixture(scope="module")
def example(tmp_path_factory):
    folder = tmp_path_factory.mktemp("example")
    (folder / "samples").symlink_to(SOURCE_DIR / "samples")
    here = os.getcwd()
    os.chdir(folder)
    try:
        printed = io.StringIO()
        namespace = {"__name__": "__example__"}
        with contextlib.redirect_stdout(printed):
            exec(compile(example_code(), "docs/python.md", "exec"), namespace)
    finally:
        os.chdir(here)
    return folder, namespace, printed.getvalue()


def test_the_example_draws_its_figure(example):
    folder, _, _ = example
    png = (folder / "zmp_x.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 10_000


def test_the_example_prints_a_line_per_step_and_setting(example):
    _, namespace, printed = example
    steps = namespace["steps"]
    assert list(steps) == ["25 Hz (default)", "8 Hz"]
    for label, rows in steps.items():
        assert len(rows) == len(namespace["analyses"][label].steps) >= 4
        assert all(np.isfinite(r["rms_m"]) and r["samples"] > 0 for r in rows)
    assert printed.count("lifts off at") == sum(len(rows) for rows in steps.values())
    # What the docs show is what the example prints.
    doc = (SOURCE_DIR / "docs" / "python.md").read_text()
    for line in printed.splitlines():
        assert line in doc, line
    # Two filters, two answers: the setting must show in the numbers.
    assert [r["rms_m"] for r in steps["8 Hz"]] != [r["rms_m"] for r in steps["25 Hz (default)"]]


def test_pooled_per_step_rms_is_the_per_phase_comparison(example):
    _, namespace, _ = example
    for label, analysis in namespace["analyses"].items():
        phase_of_swing = {"lfsensor": "single_right", "rfsensor": "single_left"}
        for foot, phase in phase_of_swing.items():
            rows = [r for r in namespace["steps"][label] if r["foot"] == foot]
            samples = sum(r["samples"] for r in rows)
            pooled = np.sqrt(sum(r["samples"] * r["rms_m"] ** 2 for r in rows) / samples)
            comparison = next(c for c in analysis.comparisons
                              if (c["a"], c["b"], c["scope"]) == ("zmp_full", "zmp_actual", phase))
            assert comparison["planar"]["samples"] == samples
            assert pooled == pytest.approx(comparison["planar"]["rms"], rel=1e-12)
