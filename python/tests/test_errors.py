"""Errors are exceptions carrying every diagnostic (path, line, column, severity, message); warnings
reach Python's warnings; a setting the library refuses is a ValueError naming it."""

import warnings

import pytest

import zmpkit
from conftest import SOURCE_DIR, sample

BROKEN = SOURCE_DIR / "tests" / "data" / "io" / "broken"
CORPUS = sorted(p.name for p in BROKEN.iterdir() if p.suffix != ".expected")


def expected_lines(name):
    path = BROKEN / (name + ".expected")
    if not path.exists():
        path = (BROKEN / name).with_suffix(".expected")
    return [line for line in path.read_text().splitlines() if line]


def test_the_corpus_is_there():
    assert len(CORPUS) >= 10


@pytest.mark.parametrize("name", CORPUS)
def test_broken_corpus_reports_what_the_library_reports(name, monkeypatch):
    # The .expected files name inputs relative to their folder, as the C++ corpus test reads them.
    monkeypatch.chdir(BROKEN)
    lines = expected_lines(name)
    expects_error = any(": error: " in line for line in lines)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        if expects_error:
            with pytest.raises(zmpkit.ZmpkitError) as raised:
                zmpkit.import_trial(name)
            diagnostics = raised.value.diagnostics
            assert any(d.severity == "error" for d in diagnostics)
            for d in diagnostics:
                if d.severity == "error":
                    assert str(d) in str(raised.value)
        else:
            diagnostics = zmpkit.import_trial(name).diagnostics
    text = "\n".join(str(d) for d in diagnostics)
    warned = "\n".join(str(w.message) for w in caught if issubclass(w.category, zmpkit.ZmpkitWarning))
    for line in lines:
        assert line in text, f"expected: {line}\ngot:\n{text}"
        if ": warning: " in line and not expects_error:
            assert line in warned, f"not warned: {line}\nwarned:\n{warned}"


def test_each_diagnostic_has_its_place(monkeypatch):
    monkeypatch.chdir(BROKEN)
    with pytest.raises(zmpkit.ZmpkitError) as raised:
        zmpkit.import_trial("misspelt_manifest.yaml")
    errors = [d for d in raised.value.diagnostics if d.severity == "error"]
    assert [(d.path, d.line, d.column) for d in errors][:2] == [
        ("misspelt_manifest.yaml", 6, 5), ("misspelt_manifest.yaml", 12, 79)]
    assert errors[0].message.startswith('unknown key "rpy_units" in a sensor (did you mean "rpy_unit"?)')


def test_a_missing_trial_names_its_path():
    with pytest.raises(zmpkit.ZmpkitError) as raised:
        zmpkit.import_trial("/nonexistent/zmpkit/walk.pos")
    d = raised.value.diagnostics[0]
    assert (d.path, d.severity, d.line, d.column) == ("/nonexistent/zmpkit/walk.pos", "error", 0, 0)
    assert "no such file or directory" in d.message


def test_warnings_become_errors_when_asked(monkeypatch):
    monkeypatch.chdir(BROKEN)
    with warnings.catch_warnings():
        warnings.simplefilter("error", zmpkit.ZmpkitWarning)
        with pytest.raises(zmpkit.ZmpkitWarning, match="truncated.pos:3: warning: 2 cells, expected 3"):
            zmpkit.import_trial("truncated.pos")


def test_a_trial_without_a_model_cannot_be_analysed(monkeypatch):
    monkeypatch.chdir(BROKEN)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", zmpkit.ZmpkitWarning)
        trial = zmpkit.import_trial("truncated.pos")
    with pytest.raises(zmpkit.ZmpkitError) as raised:
        zmpkit.analyze(trial)
    errors = [d for d in raised.value.diagnostics if d.severity == "error"]
    assert errors and errors[0].path == "truncated.pos"


@pytest.mark.parametrize("keywords, message", [
    (dict(lowpass_hz=80.0), "Nyquist"),
    (dict(contact_on=10.0, contact_off=20.0), "off"),
    (dict(sg_order=20), "order"),
    (dict(base_lowpass_hz=0.0), "base_lowpass_hz: must be > 0"),
    (dict(wrench_lowpass_hz=-1.0), "wrench_lowpass_hz: must be > 0"),
    (dict(dcm_height=-0.3), "capture-point height"),
    (dict(xcom_length=0.0), "XCoM pendulum length"),
])
def test_refused_settings_are_value_errors(walk4, keywords, message):
    with pytest.raises(ValueError, match=message):
        zmpkit.analyze(walk4, **keywords)


def test_refused_import_keywords_are_value_errors():
    with pytest.raises(ValueError, match="missing_joints"):
        zmpkit.import_trial(sample("walk4-stabilized"), missing_joints="ignore")
    with pytest.raises(ValueError, match="resample_hz"):
        zmpkit.import_trial(sample("walk4-stabilized"), resample_hz=-5.0)
    with pytest.raises(TypeError):
        zmpkit.analyze(zmpkit.import_trial(sample("walk4-stabilized")), no_such_setting=1.0)
