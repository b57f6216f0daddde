#!/usr/bin/python3
"""Reference numbers for the Eurobench REEM-C trials, computed without zmpkit.

Reads ../shared/data/eurobench-reemc/<trial>/{pos,ftl,ftr}.csv and model/{reemc.lua,robot.yaml}
with numpy alone and computes, from the Eurobench convention (eb_hum_bench's cop.py: each foot's
wrench is given at sole_pos of the foot link, with world-aligned axes):

  - the trial's uniform grid (zmpkit's documented rule: the median step of pos.csv's stamps, from
    the first stamp, as many steps as fit) with every column interpolated linearly onto it;
  - the pose of each foot link by forward kinematics written here from RBDL's Lua model rules
    (joint_frame = SpatialTransform(E, r); multi-axis joints applied in file order; the base's
    six axes tx ty tz rz ry rx);
  - per foot the exact CoP on the floor z = 0: x = p_x + (-M_y - p_z F_x) / F_z,
    y = p_y + (M_x - p_z F_y) / F_z with p = sole_pos in world;
  - contact per foot: the Schmitt trigger of docs/analysis.md (on at F_z >= 30 N, off below 15 N,
    interior gaps shorter than 0.03 s bridged, then interior contacts shorter than 0.03 s dropped);
  - the net ZMP: sum of F_z-weighted exact CoPs of the feet in contact over their summed F_z;
  - the support polygon (convex hull of the soles in contact, corners sole_shape_l/_r through the
    foot pose, projected onto the floor) and the net ZMP's signed distance to it (positive inside).

Writes tests/data/io/eurobench/reference_<trial>.json, and gaitEvents_16_1.yaml: the contact
intervals above as heel strikes (a contact's first sample) and toe offs (the first sample after
it), in eb_hum_bench's gaitEvents.yaml format, written as its gait_event_conversion.py writes one
(yaml.dump of the four lists; upstream has a gaitEvents.yaml only for trial 14/1, not shared).
Run from the project root:
  /usr/bin/python3 tests/io/eurobench_reference.py
"""

import json
import math
import os
import re
import sys

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DATA = os.path.join(ROOT, "..", "shared", "data", "eurobench-reemc")
OUT = os.path.join(ROOT, "tests", "data", "io", "eurobench")
TRIALS = ["16_1", "12_fall_mid"]
SOLE_POS = np.array([0.12, 0.0, 0.0])  # robot.yaml sole_pos
SOLE_L = np.array([[0.12, 0.08, -0.09], [0.12, 0.08, 0.12], [0.12, -0.06, 0.12], [0.12, -0.06, -0.09]])
SOLE_R = np.array([[0.12, -0.08, -0.09], [0.12, -0.08, 0.12], [0.12, 0.06, 0.12], [0.12, 0.06, -0.09]])


# --- a Lua table literal reader (the model file is one `model = {...}` table and `return model`)
def lua_tokens(text):
    text = re.sub(r"--[^\n]*", "", text)
    for m in re.finditer(r'"[^"]*"|[A-Za-z_][A-Za-z0-9_]*|-?\d+\.?\d*(?:[eE][-+]?\d+)?|[{}=,;]', text):
        yield m.group(0)


def lua_parse(tokens, i):
    if tokens[i] != "{":
        tok = tokens[i]
        if tok.startswith('"'):
            return tok[1:-1], i + 1
        try:
            return float(tok), i + 1
        except ValueError:
            return tok, i + 1
    i += 1
    array, fields = [], {}
    while tokens[i] != "}":
        if i + 1 < len(tokens) and tokens[i + 1] == "=" and re.match(r"[A-Za-z_]", tokens[i]):
            key = tokens[i]
            value, i = lua_parse(tokens, i + 2)
            fields[key] = value
        else:
            value, i = lua_parse(tokens, i)
            array.append(value)
        if tokens[i] in (",", ";"):
            i += 1
    return (fields if fields else array) if not (fields and array) else dict(fields, _array=array), i + 1


def load_frames(path):
    with open(path) as f:
        text = f.read()
    tokens = list(lua_tokens(text))
    start = tokens.index("{")
    model, _ = lua_parse(tokens, start)
    return model["frames"]


def rot(axis, angle):
    c, s = math.cos(angle), math.sin(angle)
    x, y, z = axis / np.linalg.norm(axis)
    C = 1 - c
    return np.array([[c + x * x * C, x * y * C - z * s, x * z * C + y * s],
                     [y * x * C + z * s, c + y * y * C, y * z * C - x * s],
                     [z * x * C - y * s, z * y * C + x * s, c + z * z * C]])


class Fk:
    """World pose of every frame for one configuration (RBDL's Lua conventions)."""

    def __init__(self, frames):
        self.frames = frames
        self.index = {f["name"]: i for i, f in enumerate(frames)}

    def poses(self, q_of):
        """q_of(frame_name, axis_index) -> coordinate; returns name -> (R_W, p_W)."""
        out = {}
        for f in self.frames:
            if f["parent"] == "ROOT":
                R, p = np.eye(3), np.zeros(3)
            else:
                R, p = out[f["parent"]]
            jf = f.get("joint_frame", {})
            if isinstance(jf, dict):
                r = np.array(jf.get("r", [0.0, 0.0, 0.0]), dtype=float)
                E = np.array(jf.get("E", np.eye(3)), dtype=float)
            else:
                r, E = np.zeros(3), np.eye(3)
            # X = (E, r): a point in the joint frame is p_parent = E^T p_joint + r
            p = p + R @ r
            R = R @ E.T
            joint = f.get("joint", [])
            if joint and not isinstance(joint[0], list):
                joint = [joint]
            for k, axis in enumerate(joint):
                a = np.array(axis, dtype=float)
                q = q_of(f["name"], k, len(joint))
                if np.linalg.norm(a[:3]) > 0:
                    R = R @ rot(a[:3], q)
                else:
                    p = p + R @ (a[3:] * q)
            out[f["name"]] = (R, p)
        return out


def read_csv(path):
    with open(path) as f:
        header = f.readline().strip().split(";")
    values = np.loadtxt(path, delimiter=";", skiprows=1)
    return header, values


def grid_of(t):
    h = float(np.median(np.diff(t)))
    n = int(math.floor((t[-1] - t[0]) / h + 1e-9)) + 1
    return t[0] + h * np.arange(n)


def on_grid(t_src, values, t):
    out = np.empty((len(t), values.shape[1]))
    for c in range(values.shape[1]):
        out[:, c] = np.interp(t, t_src, values[:, c], left=np.nan, right=np.nan)
    return out


def schmitt(t, fz, on=30.0, off=15.0, min_on=0.03, min_off=0.03):
    n = len(fz)
    state = np.zeros(n, dtype=bool)
    finite = np.isfinite(fz)
    s = bool(finite.any() and fz[np.argmax(finite)] >= on)
    for k in range(n):
        if finite[k]:
            s = (fz[k] >= off) if s else (fz[k] >= on)
        state[k] = s

    def runs(mask, value):
        out, k = [], 0
        while k < n:
            if mask[k] == value:
                j = k
                while j < n and mask[j] == value:
                    j += 1
                out.append((k, j))
                k = j
            else:
                k += 1
        return out

    for b, e in runs(state, False):  # interior gaps shorter than min_off: bridged
        if b > 0 and e < n and t[e] - t[b] < min_off:
            state[b:e] = True
    for b, e in runs(state, True):  # interior contacts shorter than min_on: dropped
        if b > 0 and e < n and t[e] - t[b] < min_on:
            state[b:e] = False
    return state, runs(state, True)


def hull(points):
    pts = sorted(set(map(tuple, points)))
    if len(pts) < 3:
        return pts

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower, upper = [], []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return lower[:-1] + upper[:-1]


def signed_distance(poly, x):
    d_min, inside = math.inf, True
    for i in range(len(poly)):
        a, b = np.array(poly[i]), np.array(poly[(i + 1) % len(poly)])
        ab, ax = b - a, x - a
        u = min(max(np.dot(ax, ab) / np.dot(ab, ab), 0.0), 1.0)
        d_min = min(d_min, np.linalg.norm(ax - u * ab))
        if ab[0] * ax[1] - ab[1] * ax[0] < 0:
            inside = False
    return d_min if inside else -d_min


def trial_reference(trial, fk):
    header, pos = read_csv(os.path.join(DATA, trial, "pos.csv"))
    t_pos = pos[:, 0]
    t = grid_of(t_pos)
    q = on_grid(t_pos, pos[:, 1:], t)
    col = {name: i for i, name in enumerate(header[1:])}
    base = ["base_link_tx", "base_link_ty", "base_link_tz", "base_link_rz", "base_link_ry", "base_link_rx"]
    feet = {}
    for name, file, corners in (("ftl", "ftl.csv", SOLE_L), ("ftr", "ftr.csv", SOLE_R)):
        _, ft = read_csv(os.path.join(DATA, trial, file))
        feet[name] = {"w": on_grid(ft[:, 0], ft[:, 1:], t), "corners": corners}
    link_of = {"ftl": "leg_left_6_link", "ftr": "leg_right_6_link"}
    n = len(t)
    for foot in feet.values():
        foot["p"] = np.full((n, 3), np.nan)
        foot["sole"] = [None] * n
    for k in range(n):
        def q_of(frame, axis, count, k=k):
            if frame == "base_link":
                return q[k, col[base[axis]]]
            return q[k, col[frame.replace("_link", "_joint")]]
        poses = fk.poses(q_of)
        for name, foot in feet.items():
            R, p = poses[link_of[name]]
            foot["p"][k] = p + R @ SOLE_POS
            foot["sole"][k] = [(p + R @ c)[:2] for c in foot["corners"]]
    out = {"trial": trial, "samples": n, "dt": float(t[1] - t[0]), "feet": {}, "checkpoints": []}
    num = np.zeros((n, 2))
    den = np.zeros(n)
    for name, foot in feet.items():
        w, p = foot["w"], foot["p"]
        F, M = w[:, 0:3], w[:, 3:6]
        cop = np.stack([p[:, 0] + (-M[:, 1] - p[:, 2] * F[:, 0]) / F[:, 2],
                        p[:, 1] + (M[:, 0] - p[:, 2] * F[:, 1]) / F[:, 2]], axis=1)
        contact, intervals = schmitt(t, F[:, 2])
        foot["cop"], foot["contact"], foot["contact_intervals_raw"] = cop, contact, intervals
        num += np.where(contact[:, None], cop * F[:, 2:3], 0.0)
        den += np.where(contact, F[:, 2], 0.0)
        out["feet"][name] = {
            "contact_samples": int(contact.sum()),
            "contact_intervals": [[int(b), int(e)] for b, e in intervals],
            "cop_mean": [float(np.nanmean(cop[contact, 0])), float(np.nanmean(cop[contact, 1]))],
            "sole_height_mean_in_contact": float(np.nanmean(p[contact, 2])),
        }
    any_contact = np.zeros(n, dtype=bool)
    for foot in feet.values():
        any_contact |= foot["contact"]
    zmp = np.where(any_contact[:, None], num / np.where(den > 0, den, np.nan)[:, None], np.nan)
    margin = np.full(n, np.nan)
    for k in range(n):
        corners = []
        for foot in feet.values():
            if foot["contact"][k]:
                corners += foot["sole"][k]
        if corners and np.all(np.isfinite(zmp[k])):
            margin[k] = signed_distance(hull([tuple(c) for c in corners]), zmp[k])
    least = int(np.nanargmin(margin))
    out["zmp_mean"] = [float(np.nanmean(zmp[:, 0])), float(np.nanmean(zmp[:, 1]))]
    out["zmp_undefined"] = int(np.sum(~np.isfinite(zmp[:, 0])))
    out["margin_least"] = float(margin[least])
    out["margin_least_sample"] = least
    out["margin_mean"] = float(np.nanmean(margin))
    out["outside_samples"] = int(np.sum(margin < 0))
    phase = [("double" if a and b else "single_left" if a else "single_right" if b else "flight")
             for a, b in zip(feet["ftl"]["contact"], feet["ftr"]["contact"])]
    out["phase_samples"] = {p: phase.count(p) for p in ("single_left", "single_right", "double", "flight")}
    for k in range(0, n, max(1, n // 40)):
        row = {"sample": k, "t": float(t[k]), "zmp": [float(zmp[k, 0]), float(zmp[k, 1])], "margin": float(margin[k])}
        for name, foot in feet.items():
            row[name] = [float(foot["cop"][k, 0]), float(foot["cop"][k, 1])] if foot["contact"][k] else None
        out["checkpoints"].append(row)
    out["_events"] = {name: [[float(t[b]) for b, e in feet[name]["contact_intervals_raw"]],
                             [float(t[e]) for b, e in feet[name]["contact_intervals_raw"] if e < n]]
                      for name in feet}
    return out


def write_gait_events(ref, path):
    import yaml  # Debian's python3-yaml: the writer eb_hum_bench uses
    l_strike, l_off = ref["_events"]["ftl"]
    r_strike, r_off = ref["_events"]["ftr"]
    with open(path, "w") as f:
        yaml.dump({"l_heel_strike": l_strike, "l_toe_off": l_off, "r_heel_strike": r_strike, "r_toe_off": r_off}, f,
                  allow_unicode=True)


def main():
    if not os.path.isdir(DATA):
        sys.exit(f"{DATA} is not there")
    fk = Fk(load_frames(os.path.join(DATA, "model", "reemc.lua")))
    os.makedirs(OUT, exist_ok=True)
    for trial in TRIALS:
        ref = trial_reference(trial, fk)
        if trial == "16_1":
            write_gait_events(ref, os.path.join(OUT, "gaitEvents_16_1.yaml"))
        del ref["_events"]
        path = os.path.join(OUT, f"reference_{trial}.json")
        with open(path, "w") as f:
            json.dump(ref, f, indent=1, allow_nan=True)
            f.write("\n")
        print(f"{path}: {ref['samples']} samples, least margin {ref['margin_least'] * 1000:.2f} mm at sample "
              f"{ref['margin_least_sample']}, phases {ref['phase_samples']}")


if __name__ == "__main__":
    main()
