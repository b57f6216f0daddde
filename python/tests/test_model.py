"""load_model and Model: what the model holds against `zmpkit model info --json`, the CoM against an
independent sum over the link poses, the base pose's effect in closed form, and errors with lines."""

import json

import numpy as np
import pytest

import zmpkit
from conftest import SOURCE_DIR, run_cli

ROBOT = SOURCE_DIR / "samples" / "robot"
BROKEN_VRML = SOURCE_DIR / "tests" / "data" / "models" / "vrml" / "broken"


@pytest.fixture(scope="module")
def zmpbot():
    return zmpkit.load_model(ROBOT / "zmpbot.wrl")


@pytest.fixture(scope="module")
def info():
    return json.loads(run_cli("model", "info", ROBOT / "zmpbot.wrl", "--json").stdout)


def test_model_holds_what_model_info_says(zmpbot, info):
    assert zmpbot.name == info["name"]
    assert zmpbot.total_mass == info["total_mass"]
    assert zmpbot.nq == info["dof"] == 12
    assert zmpbot.floating_base == info["floating_base"]
    assert [l["name"] for l in zmpbot.links] == [l["name"] for l in info["links"]]
    assert [l["mass"] for l in zmpbot.links] == [l["mass"] for l in info["links"]]
    assert [list(l["p_LLcom"]) for l in zmpbot.links] == [l["com"] for l in info["links"]]
    assert [s["name"] for s in zmpbot.sensors] == [s["name"] for s in info["sensors"]]
    assert [s["name"] for s in zmpbot.soles] == [s["name"] for s in info["soles"]]
    assert [s["polygon_F"].tolist() for s in zmpbot.soles] == [s["polygon"] for s in info["soles"]]
    movable = [j for j in info["joints"] if j["type"] in ("revolute", "prismatic")]
    assert zmpbot.joint_names == [j["name"] for j in sorted(movable, key=lambda j: j["index"])]


def test_com_at_zero_is_model_infos(zmpbot, info):
    assert zmpbot.com().tolist() == info["com_at_zero_configuration"]


def test_com_equals_the_mass_weighted_link_coms(zmpbot):
    # An independent computation: Σ m_i (X_WL_i · c_i) / Σ m_i from the link poses and masses.
    rng = np.random.default_rng(7)
    q = rng.uniform(-0.5, 0.5, zmpbot.nq)
    poses = zmpbot.link_poses(q)
    total = sum(l["mass"] for l in zmpbot.links)
    com = sum(l["mass"] * (poses[l["name"]][:3, :3] @ l["p_LLcom"] + poses[l["name"]][:3, 3]) for l in zmpbot.links) / total
    np.testing.assert_allclose(zmpbot.com(q), com, rtol=0, atol=1e-12)
    assert total == pytest.approx(zmpbot.total_mass, abs=1e-12)


def test_base_pose_moves_and_turns_everything(zmpbot):
    q = np.linspace(-0.3, 0.3, zmpbot.nq)
    X = np.eye(4)
    c, s = np.cos(0.4), np.sin(0.4)
    X[:3, :3] = [[c, -s, 0], [s, c, 0], [0, 0, 1]]
    X[:3, 3] = [1.0, -2.0, 0.5]
    default_base = zmpbot.link_poses(q)[zmpbot.links[0]["name"]]
    # The CoM in the base frame is the same whatever the base pose: p_WCom = X_WB · p_BCom.
    p_BCom = np.linalg.inv(default_base) @ np.append(zmpbot.com(q), 1.0)
    np.testing.assert_allclose(zmpbot.com(q, X), (X @ p_BCom)[:3], atol=1e-12)
    np.testing.assert_allclose(zmpbot.link_poses(q, X)[zmpbot.links[0]["name"]], X, atol=1e-15)


def test_wrong_configurations_are_value_errors(zmpbot):
    with pytest.raises(ValueError, match="q has 3 values; the model has 12"):
        zmpbot.com([0.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="4x4"):
        zmpbot.com(None, np.eye(3))


def test_the_twins_weigh_the_same(zmpbot):
    urdf = zmpkit.load_model(ROBOT / "zmpbot.urdf", sole_files=[ROBOT / "zmpbot.rsdf"])
    assert urdf.total_mass == pytest.approx(zmpbot.total_mass, abs=1e-9)
    assert urdf.nq == zmpbot.nq


@pytest.mark.parametrize("file, message", [
    ("negative_mass.wrl", "mass -2.5 of Segment 'J1_LINK' is negative"),
    ("unknown_field.wrl", "unknown field 'jointAxs' on Joint"),
    ("truncated.wrl", "end of file inside Joint 'J1'"),
])
def test_a_broken_model_raises_with_its_line(file, message):
    path = BROKEN_VRML / file
    marker = next((n for n, line in enumerate(path.read_text().splitlines(), 1) if "ERROR-HERE" in line), None)
    with pytest.raises(zmpkit.ZmpkitError) as raised:
        zmpkit.load_model(path)
    errors = [d for d in raised.value.diagnostics if d.severity == "error"]
    assert len(errors) == 1
    assert errors[0].path == str(path)
    assert message in errors[0].message
    if marker is not None:
        assert errors[0].line == marker
    assert str(errors[0]) in str(raised.value)


def test_a_missing_model_file_raises():
    with pytest.raises(zmpkit.ZmpkitError) as raised:
        zmpkit.load_model("/nonexistent/zmpkit/robot.wrl")
    assert raised.value.diagnostics[0].path == "/nonexistent/zmpkit/robot.wrl"
