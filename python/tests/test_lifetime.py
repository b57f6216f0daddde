"""Arrays are views of the library's buffers that keep them alive: an array outlives its Analysis
and its Trial, and cannot be written through."""

import gc

import numpy as np
import pytest

import zmpkit
from conftest import sample


def test_series_are_views_not_copies(walk4):
    analysis = zmpkit.analyze(walk4)
    a, b = analysis.series["zmp_full"], analysis.series["zmp_full"]
    assert np.shares_memory(a, b)
    assert not a.flags.owndata and not a.flags.writeable
    assert a.shape == (len(analysis), 2) and analysis.series["com"].shape == (len(analysis), 3)


def test_an_array_outlives_its_analysis(walk4):
    analysis = zmpkit.analyze(walk4)
    zmp, com, fz, t = (analysis.series["zmp_full"], analysis.series["com"], analysis.series["fz:lfsensor"],
                       analysis.t)
    copies = [np.array(x) for x in (zmp, com, fz, t)]
    del analysis
    gc.collect()
    # Churn the allocator: freed buffers would now hold other analyses' numbers.
    others = [zmpkit.analyze(walk4, lowpass_hz=5.0 + k, no_mass_compensation=True) for k in range(4)]
    junk = [np.full(len(walk4) * 3, 1e300) for _ in range(50)]
    for view, copy in zip((zmp, com, fz, t), copies):
        np.testing.assert_array_equal(view, copy)
    assert others and junk


def test_a_channel_outlives_its_trial():
    trial = zmpkit.import_trial(sample("walk4-open"))
    q = trial.channels["joint_positions"].values
    t = trial.t
    copy_q, copy_t = np.array(q), np.array(t)
    del trial
    gc.collect()
    junk = [zmpkit.import_trial(sample("walk4-open")) for _ in range(3)]
    np.testing.assert_array_equal(q, copy_q)
    np.testing.assert_array_equal(t, copy_t)
    assert junk


def test_views_are_read_only(walk4):
    analysis = zmpkit.analyze(walk4)
    with pytest.raises(ValueError, match="read-only"):
        analysis.series["zmp_actual"][0, 0] = 1.0
    with pytest.raises(ValueError, match="read-only"):
        walk4.channels["base_position"].values[0, 0] = 1.0


def test_undefined_is_nan_never_zero(walk4):
    analysis = zmpkit.analyze(walk4)
    counts = analysis.counts["undefined_samples_per_series"]
    for name, undefined in counts.items():
        values = analysis.series[name]
        assert int(np.isnan(values).any(axis=1).sum()) == undefined, name
    # The feet's CoPs are undefined in swing: some NaN must be there for this test to mean something.
    assert counts["cop_exact:lfsensor"] > 0


def test_dicts_are_the_callers_to_change(walk4):
    analysis = zmpkit.analyze(walk4)
    metrics = analysis.metrics
    metrics["settings"]["dt_s"] = -1.0
    assert analysis.metrics["settings"]["dt_s"] == analysis.dt
    assert analysis.settings["dt_s"] == analysis.dt
