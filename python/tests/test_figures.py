"""zmpkit.figures draws the library's figure set: each figure's PNG, SVG and CSV, Fig.1's 3-D robot
included, are the bytes `zmpkit figures` writes for the same trial; a Figure shows in a notebook as PNG."""

import re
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


def test_every_figure_is_the_clis_to_the_byte(drawn):
    figures, cli_out, py_out = drawn
    assert len(figures) >= 9
    cli_stems = {p.stem for p in cli_out.glob("*.png")}
    assert "fig1_robot_model" in cli_stems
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


def test_fig1_is_the_robot_in_3d_redrawn_for_each_resolution(drawn, tmp_path):
    figures, cli_out, _ = drawn
    fig1 = figures["fig1_robot_model"]
    assert fig1.png(100) == (cli_out / "fig1_robot_model.png").read_bytes()
    # As the CLI's, Fig.1's SVG depends on the dpi it is drawn at (its embedded raster image). Cairo
    # numbers an SVG's images by a counter of the process ("image84"): after other drawings the same
    # image gets another number, so the ids are compared apart from it.
    fig1.save(tmp_path / "fig1.svg", dpi=100)
    image_ids = lambda svg: re.sub(rb"image[0-9]+", b"image#", svg)
    assert image_ids((tmp_path / "fig1.svg").read_bytes()) == image_ids((cli_out / "fig1_robot_model.svg").read_bytes())
    assert fig1.svg().startswith(b"<?xml") and fig1.pdf()[:5] == b"%PDF-"
    # Its 3-D image is raster: a PNG at another dpi is drawn anew at that resolution, not scaled.
    small, large = fig1.png(50), fig1.png(200)
    width = lambda png: int.from_bytes(png[16:20], "big")
    assert abs(width(large) - 4 * width(small)) <= 4  # the page size in pixels, each rounded
    fig1.save(tmp_path / "fig1.png", dpi=100)
    assert (tmp_path / "fig1.png").read_bytes() == (cli_out / "fig1_robot_model.png").read_bytes()
    lines = fig1.csv.splitlines()
    assert lines[0].startswith("link [#]") and len(lines) > 10


def test_fig1_settings_are_the_clis(walk4, tmp_path):
    analysis = zmpkit.analyze(walk4)
    cli_out = tmp_path / "cli"
    run_cli("figures", sample("walk4-stabilized"), "--out", cli_out, "--formats", "png", "--dpi", "60",
            "--fig1-time", "2.5", "--fig1-camera", "side")
    fig1 = zmpkit.figures(analysis, fig1_time=2.5, fig1_camera="side")["fig1_robot_model"]
    assert fig1.png(60) == (cli_out / "fig1_robot_model.png").read_bytes()
    assert "fig1_robot_model" not in zmpkit.figures(analysis, fig1=False)
    with pytest.raises(ValueError, match="camera preset"):
        zmpkit.figures(analysis, fig1_camera="below")
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        figures = zmpkit.figures(analysis, fig1_time=1000.0)
    assert "fig1_robot_model" not in figures
    assert any("skipped fig1_robot_model" in str(w.message) for w in caught if issubclass(w.category, zmpkit.ZmpkitWarning))
