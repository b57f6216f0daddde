"""zmpkit.report runs `zmpkit report`'s library: the same metrics tables as the CLI for the same trials,
progress once per trial, results the CLI reuses, and a failing callback raised after the run."""

import pytest

import zmpkit
from conftest import run_cli, sample

TRIALS = [sample("walk4-stabilized"), sample("sway")]


@pytest.fixture(scope="module")
def reports(tmp_path_factory):
    cli_out, py_out = tmp_path_factory.mktemp("cli"), tmp_path_factory.mktemp("py")
    run_cli("report", *TRIALS, "--out", cli_out, "-j", "2", "--quiet")
    calls = []
    summary = zmpkit.report(TRIALS, py_out, jobs=2, progress=calls.append)
    return summary, calls, cli_out, py_out


def test_the_tables_are_the_clis(reports):
    summary, _, cli_out, py_out = reports
    assert summary["trials"] == 2 and summary["failed"] == 0 and summary["failures"] == []
    assert summary["index"] == str(py_out / "index.html")
    for name in ["metrics.csv", "metrics.json"]:
        assert (py_out / name).read_bytes() == (cli_out / name).read_bytes(), name


def test_progress_is_called_once_per_trial(reports):
    _, calls, _, _ = reports
    assert sorted(c["done"] for c in calls) == [1, 2]
    assert all(c["total"] == 2 and c["ok"] and not c["reused"] for c in calls)
    assert sorted(c["trial"] for c in calls) == ["sway", "walk4-stabilized"]


def test_the_cli_reuses_what_python_saved(reports):
    _, _, _, py_out = reports
    again = run_cli("report", *TRIALS, "--out", py_out, "-j", "1")
    assert again.stderr.count("unchanged") == 2, again.stderr


def test_a_failing_callback_is_raised_after_the_run(tmp_path):
    def explode(progress):
        raise RuntimeError("from the callback")
    with pytest.raises(RuntimeError, match="from the callback"):
        zmpkit.report([sample("sway")], tmp_path, jobs=1, progress=explode)


def test_a_missing_trial_is_a_failed_row_not_an_exception(tmp_path):
    summary = zmpkit.report([sample("sway"), tmp_path / "no-such-trial"], tmp_path / "out", jobs=1)
    assert summary["trials"] == 2 and summary["failed"] == 1
    assert summary["failures"][0]["trial"] and "no-such-trial" in summary["failures"][0]["error"]


def test_bad_arguments(tmp_path):
    with pytest.raises(ValueError, match="not both or neither"):
        zmpkit.report([], tmp_path)
    with pytest.raises(ValueError, match="jobs"):
        zmpkit.report([sample("sway")], tmp_path, jobs=0)
    bad = tmp_path / "batch.yaml"
    bad.write_text("trials:\n  - path: x\ngatez: {}\n")
    with pytest.raises(zmpkit.ZmpkitError) as raised:
        zmpkit.report(out=tmp_path / "out", batch=bad)
    assert any(d.path == str(bad) and d.line > 0 for d in raised.value.diagnostics)
