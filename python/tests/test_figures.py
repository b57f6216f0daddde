"""zmpkit.figures draws the library's figure set: each 2-D figure's PNG, SVG and CSV are the bytes
`zmpkit figures` writes for the same trial; a Figure shows in a notebook as PNG."""

import warnings

import pytest

import zmpkit
from conftest import run_cli, sample


@pytest.fixture(scope="module")
def drawn(tmp_path_factory):
    cli_out, py_out = tmp_path_factory.mktemp("cli"), tmp_path_factory.mktemp("py")
    run_cli("figures", sample("walk4-stabilized"), "--out", cli_out, "--formats", "png,svg", "--dpi", "100",
            "--lowpass-hz", "12")
    analysis = zmpkit.analyze(zmpkit.import_trial(sample("walk4-stabilized")), lowpass_hz=12.0)
    figures = zmpkit.figures(analysis, py_out, formats=["png", "svg"], dpi=100)
    return figures, cli_out, py_out


def test_every_2d_figure_is_the_clis_to_the_byte(drawn):
    figures, cli_out, py_out = drawn
    assert len(figures) >= 8
    cli_stems = {p.stem for p in cli_out.glob("*.png")} - {"fig1_robot_model"}
    assert set(figures) == cli_stems
    for name in figures:
        for ext in ("png", "svg", "csv"):
            assert (py_out / f"{name}.{ext}").read_bytes() == (cli_out / f"{name}.{ext}").read_bytes(), f"{name}.{ext}"


def test_a_figure_renders_to_bytes(drawn):
    figures, cli_out, _ = drawn
    fig = figures["fig3_reference_zmp"]
    assert fig._repr_png_() == fig.png(100) == (cli_out / "fig3_reference_zmp.png").read_bytes()
    assert fig.svg() == (cli_out / "fig3_reference_zmp.svg").read_bytes()
    assert fig.pdf()[:5] == b"%PDF-"
    assert fig.csv == (cli_out / "fig3_reference_zmp.csv").read_text()


def test_figure_settings_are_checked(walk4):
    analysis = zmpkit.analyze(walk4)
    with pytest.raises(ValueError, match="dpi"):
        zmpkit.figures(analysis, dpi=5)
    with pytest.raises(ValueError, match="not a format"):
        zmpkit.figures(analysis, formats=["gif"])
    with pytest.raises(ValueError, match="window"):
        zmpkit.figures(analysis, window=(2.0, 1.0))
    with pytest.raises(ValueError, match="not a format"):
        zmpkit.figures(analysis)["fig3_reference_zmp"].save("figure.gif")


def test_a_window_outside_the_trial_leaves_figures_out_with_a_warning(walk4):
    analysis = zmpkit.analyze(walk4)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        figures = zmpkit.figures(analysis, window=(100.0, 101.0))
    skipped = [str(w.message) for w in caught if issubclass(w.category, zmpkit.ZmpkitWarning)]
    assert len(figures) < len(zmpkit.figures(analysis))
    assert skipped and all(": note: skipped " in s for s in skipped)
