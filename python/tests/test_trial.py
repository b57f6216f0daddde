"""import_trial and Trial: time base, channels and report against `zmpkit info --json`; channels as
views of the trial's buffers; a model given as a path or a Model."""

import json

import numpy as np
import pytest

import zmpkit
from conftest import SAMPLE_TRIALS, SOURCE_DIR, run_cli, sample


@pytest.mark.parametrize("name", SAMPLE_TRIALS)
def test_trial_matches_info_json(name):
    info = json.loads(run_cli("info", sample(name), "--json").stdout)
    trial = zmpkit.import_trial(sample(name))
    assert trial.name == info["name"]
    assert len(trial) == info["samples"] == trial.t.shape[0]
    assert trial.t[0] == info["t_first"] and trial.t[-1] == info["t_last"]
    assert np.all(np.diff(trial.t) > 0)
    assert trial.model.name == info["model"]
    channels = list(trial.channels.values())
    assert [(c.role, c.qualifier, c.frame, c.source, c.components) for c in channels] == [
        (c["role"], c["qualifier"], c["frame"], c["source"], c["components"]) for c in info["channels"]]
    assert [int(np.isnan(c.values).sum()) for c in channels] == [c["masked"] for c in info["channels"]]
    for c in channels:
        assert c.values.shape == (len(trial), len(c.components))
        assert c.values.dtype == np.float64
        np.testing.assert_array_equal(c.valid, np.isfinite(c.values))
        assert len(c.units) == len(c.components)
    # The report is zmpkit info --json's document, key for key (one making in the library), plus its text.
    report = dict(trial.report)
    assert "rows" in report.pop("text")
    assert report == info
    assert report["time_base"]["method"] == "as logged" and report["resolved"]["feet"]


def test_units_and_frames(walk4):
    force = walk4.channels["foot_force:lfsensor"]
    assert force.units == ["N", "N", "N"] and force.frame == "lfsensor"
    assert walk4.channels["foot_moment:lfsensor"].units == ["N.m"] * 3
    assert walk4.channels["joint_positions"].units == ["rad"] * 12  # zmpbot's joints are all revolute
    assert walk4.channels["base_position"].units == ["m"] * 3


def test_channels_and_time_are_views(walk4):
    a, b = walk4.channels["joint_positions"].values, walk4.channels["joint_positions"].values
    assert np.shares_memory(a, b) and not a.flags.owndata and not a.flags.writeable
    assert np.shares_memory(walk4.t, walk4.t)


def test_model_override_as_path_and_as_model(walk4):
    robot = SOURCE_DIR / "samples" / "robot" / "zmpbot.urdf"
    by_path = zmpkit.import_trial(sample("walk4-stabilized"), model=robot)
    assert by_path.model.source_path.endswith("zmpbot.urdf")
    loaded = zmpkit.load_model(robot)
    by_model = zmpkit.import_trial(sample("walk4-stabilized"), model=loaded)
    assert by_model.model.source_path == loaded.source_path
    assert by_model.model.total_mass == loaded.total_mass


def test_resampling_keyword(walk4):
    resampled = zmpkit.import_trial(sample("walk4-stabilized"), resample_hz=50.0)
    assert resampled.report["time_base"]["method"] == "resampled"
    assert resampled.report["time_base"]["rate_hz"] == pytest.approx(50.0)
    assert len(resampled) == pytest.approx(len(walk4) / 2, abs=2)
