"""lowpass_hz="auto" (Winter's residual analysis) and derivatives= as the CLI's --lowpass-hz auto and --derivatives."""

import json

import pytest

import zmpkit
from conftest import run_cli, sample


def settings(analysis):
    return analysis.metrics["settings"]


def test_lowpass_auto_chooses_and_reports_the_cut_offs():
    trial = zmpkit.import_trial(sample("walk4-stabilized"))
    analysis = zmpkit.analyze(trial, lowpass_hz="auto")
    choices = settings(analysis)["lowpass_auto"]
    assert [c["group"] for c in choices][0] == "joints"
    joints = choices[0]
    # Found or not, the filter used is stated and is the one in motion_lowpass.
    assert settings(analysis)["motion_lowpass"]["cutoff_hz"] == pytest.approx(joints["used_hz"])
    assert joints["method"] == "Winter's residual analysis"
    # The default run has none.
    assert settings(zmpkit.analyze(trial))["lowpass_auto"] == []


def test_lowpass_auto_is_the_cli_s(tmp_path):
    analysis = zmpkit.analyze(zmpkit.import_trial(sample("walk4-stabilized")), lowpass_hz="auto")
    run_cli("analyze", sample("walk4-stabilized"), "--lowpass-hz", "auto", "--out", tmp_path)
    cli = json.loads((tmp_path / "metrics.json").read_text())["settings"]
    assert cli["lowpass_auto"] == settings(analysis)["lowpass_auto"]
    assert cli["base_lowpass"] == settings(analysis)["base_lowpass"]


def test_derivatives_keyword_is_checked_and_reported():
    trial = zmpkit.import_trial(sample("walk4-stabilized"))
    assert settings(zmpkit.analyze(trial, derivatives="differentiate"))["derivatives"]["mode"] == "differentiate"
    with pytest.raises(ValueError, match="derivatives"):
        zmpkit.analyze(trial, derivatives="guess")
    with pytest.raises(ValueError, match="lowpass_hz"):
        zmpkit.analyze(trial, lowpass_hz="sometimes")
