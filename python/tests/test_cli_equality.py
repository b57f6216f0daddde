"""The module's results equal the CLI's for the same trial and settings: every column of series.csv
(printed by the library at 9 significant digits, so compared as the same text), events.csv, and
metrics.json (shortest round-trip doubles: equal to the bit after json.load)."""

import csv
import json
import math

import pytest

import zmpkit
from conftest import SAMPLE_TRIALS, run_cli, sample

# Settings as Python keywords and as the CLI's flags: the two spellings must mean the same analysis.
SETTINGS = {
    "defaults": ({}, []),
    "filters": (
        dict(lowpass_hz=10.0, lowpass_order=3, sg_window=0.07, sg_order=2, wrench_lowpass_hz=15.0, contact_on=40.0,
             contact_off=20.0, min_contact=0.05, min_gap=0.02, no_mass_compensation=True, sweep=[5.0, 50.0],
             max_lag=0.2, max_zmp_speed=1.5, outside_sole=0.02),
        ["--lowpass-hz", "10", "--lowpass-order", "3", "--sg-window", "0.07", "--sg-order", "2",
         "--wrench-lowpass-hz", "15", "--contact-on", "40", "--contact-off", "20", "--min-contact", "0.05",
         "--min-gap", "0.02", "--no-mass-compensation", "--sweep", "5,50", "--max-lag", "0.2",
         "--max-zmp-speed", "1.5", "--outside-sole", "0.02"]),
    "switches": (
        dict(no_lowpass=True, no_savitzky_golay=True, base_lowpass_hz=5.0, h_ref=0.55, plane_z=0.001,
             max_logged_link_rms=0.02),
        ["--no-lowpass", "--no-savitzky-golay", "--base-lowpass-hz", "5", "--h-ref", "0.55", "--plane-z", "0.001",
         "--max-logged-link-rms", "0.02"]),
    "no_base_lowpass": (dict(no_base_lowpass=True), ["--no-base-lowpass"]),
    "balance": (dict(dcm_height=0.5, xcom_length=0.62), ["--dcm-height", "0.5", "--xcom-length", "0.62"]),
}

CASES = [(t, "defaults") for t in SAMPLE_TRIALS] + [("walk4-stabilized", s) for s in SETTINGS if s != "defaults"]


def cell(value):
    """A number as the library's series.csv writes it: fmt's {:.9g}, "nan" when undefined, "inf" for
    the capture point's time to the boundary when it never reaches it."""
    if math.isfinite(value):
        return format(value, ".9g")
    return "inf" if value == math.inf else "nan"


@pytest.fixture(scope="module", params=CASES, ids=[f"{t}-{s}" for t, s in CASES])
def case(request, tmp_path_factory):
    trial_name, setting = request.param
    keywords, flags = SETTINGS[setting]
    out = tmp_path_factory.mktemp(f"{trial_name}-{setting}")
    run_cli("analyze", sample(trial_name), "--out", out, *flags)
    analysis = zmpkit.analyze(zmpkit.import_trial(sample(trial_name)), **keywords)
    return analysis, out


def expected_columns(analysis):
    """series.csv's header, without units, from the module's series names and shapes: the phase column
    comes after the feet's and before the margins'."""
    columns = ["t"]
    for name in analysis.series_names:
        if name.startswith("margin:") and "phase" not in columns:
            columns.append("phase")
        values = analysis.series[name]
        columns += [f"{name}.{axis}" for axis in "xyz"[: values.shape[1]]] if values.ndim == 2 else [name]
    if "phase" not in columns:
        columns.append("phase")
    return columns


def test_series_csv_equals_every_series(case):
    analysis, out = case
    with open(out / "series.csv", newline="") as f:
        rows = list(csv.reader(f))
    header = [h.split(" [")[0] for h in rows[0]]
    data = rows[1:]
    assert header == expected_columns(analysis)
    assert len(data) == len(analysis)
    columns = {name: [row[i] for row in data] for i, name in enumerate(header)}
    assert columns["t"] == [cell(v) for v in analysis.t]
    assert columns["phase"] == analysis.phase
    compared = 0
    for name in analysis.series_names:
        values = analysis.series[name]
        assert values.dtype == ("bool" if name.startswith("contact:") else "float64"), name
        assert values.shape[0] == len(analysis), name
        if name.startswith("contact:"):
            assert columns[name] == ["1" if v else "0" for v in values], name
        elif values.ndim == 2:
            for i, axis in enumerate("xyz"[: values.shape[1]]):
                assert columns[f"{name}.{axis}"] == [cell(v) for v in values[:, i]], f"{name}.{axis}"
        else:
            assert columns[name] == [cell(v) for v in values], name
        compared += 1
    assert compared >= 20


def test_metrics_json_equals_the_dict(case):
    analysis, out = case
    with open(out / "metrics.json") as f:
        assert json.load(f) == analysis.metrics
    assert analysis.settings == analysis.metrics["settings"]
    assert analysis.comparisons == analysis.metrics["comparisons"]
    assert analysis.checks == analysis.metrics["sanity"]


def test_events_and_intervals_equal_the_csvs(case):
    analysis, out = case
    with open(out / "events.csv", newline="") as f:
        events = list(csv.reader(f))[1:]
    assert events == [[cell(e["time_s"]), str(e["sample"]), e["foot"], e["event"]] for e in analysis.events]
    with open(out / "intervals.csv", newline="") as f:
        rows = list(csv.reader(f))[1:]
    phases = [r for r in rows if r[0] == "phase"]
    assert [[r[1], r[3], r[4], r[5], r[6]] for r in phases] == [
        [p["phase"], cell(p["begin_s"]), cell(p["end_s"]), str(p["first_sample"]), str(p["samples"])]
        for p in analysis.phases]
    contacts = [r for r in rows if r[0] == "contact"]
    assert [[r[2], r[3], r[5], r[6]] for r in contacts] == [
        [c["foot"], cell(c["begin_s"]), str(c["first_sample"]), str(c["samples"])] for c in analysis.contacts]
    flags = [r for r in rows if r[0] == "flag"]
    assert [[r[1], r[2], r[5], r[6], r[7]] for r in flags] == [
        [g["cause"], g["series"], str(g["first_sample"]), str(g["samples"]), format(g["worst"], ".6g")]
        for g in analysis.flags]


def test_write_gives_the_cli_files(case, tmp_path):
    analysis, out = case
    analysis.write(tmp_path)
    for name in ["series.csv", "events.csv", "intervals.csv", "sweep.csv", "metrics.json"]:
        assert (tmp_path / name).read_bytes() == (out / name).read_bytes(), name


def test_steps_match_metrics():
    analysis = zmpkit.analyze(zmpkit.import_trial(sample("walk4-stabilized")))
    assert len(analysis.steps) >= 4
    assert [{k: s[k] for k in ("foot", "liftoff_s", "touchdown_s")} for s in analysis.steps] == \
        analysis.metrics["phases"]["steps"]
    for s in analysis.steps:
        contact = analysis.series["contact:" + s["foot"]]
        assert not contact[s["swing_first_sample"]:s["swing_end_sample"]].any()
        assert contact[s["stance_first_sample"]:s["stance_end_sample"]].all()
