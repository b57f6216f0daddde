#!/usr/bin/python3
"""Independent reference numbers for the iCub walk (../shared/data/icub-diligent/walking.mat).

Reads the MAT-file with h5py (not zmpkit) and computes, on the file's own (irregular) stamps:
  - each foot's contact by a Schmitt trigger at zmpkit's default settings (make 30 N, break 15 N;
    gaps shorter than 0.03 s bridged, then contacts shorter than 0.03 s dropped; edges kept);
  - the net ZMP under the normal-force-only convention: each foot's CoP at its logged foot point
    (lfPos, rfPos), the net ZMP their F_z-weighted mean (only feet in contact, as zmpkit's net ZMP);
  - the least margin of that net ZMP to the support polygon: the convex hull of the soles in
    contact, each sole the bounding box of the URDF's sole skin taxels (as icub_walking.yaml's
    soles), placed by the logged foot pose (lfPos/lfRot: roll, pitch, yaw).
Writes icub_reference.csv (every 5th stamp: t, contact flags, net ZMP, each foot's CoP point) and
icub_reference_summary.csv (contact intervals and the least margin), which
tests/io/mat_real_test.cpp compares with zmpkit's analysis.
Usage: /usr/bin/python3 tests/data/matlab/icub_reference.py [path/to/walking.mat]
"""
import os
import re
import sys

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, "..", "..", "..", "..", "shared", "data", "icub-diligent")
MAKE_N, BREAK_N, MIN_ON_S, MIN_OFF_S = 30.0, 15.0, 0.03, 0.03


def schmitt(t, fz):
    on = np.zeros(len(fz), dtype=bool)
    state = fz[0] >= MAKE_N
    for k, f in enumerate(fz):
        if state and f < BREAK_N:
            state = False
        elif not state and f >= MAKE_N:
            state = True
        on[k] = state

    def runs(flags, value):
        out, k = [], 0
        while k < len(flags):
            if flags[k] == value:
                j = k
                while j < len(flags) and flags[j] == value:
                    j += 1
                out.append((k, j))
                k = j
            else:
                k += 1
        return out

    for b, e in runs(on, False):  # bridge short gaps between two contacts
        if b > 0 and e < len(on) and t[e] - t[b] < MIN_OFF_S:
            on[b:e] = True
    for b, e in runs(on, True):  # then drop short contacts
        if b > 0 and e < len(on) and t[e] - t[b] < MIN_ON_S:
            on[b:e] = False
    return on, runs(on, True)


def rpy_matrix(r, p, y):
    cr, sr, cp, sp, cy, sy = np.cos(r), np.sin(r), np.cos(p), np.sin(p), np.cos(y), np.sin(y)
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])


def sole_boxes(urdf):
    """Bounding box of the sole skin taxels in each sole frame (l_foot -> l_sole: (0.0035, 0, 0.0145), roll pi)."""
    text = open(urdf).read()
    boxes = {}
    for side in "lr":
        pts = [np.array([float(v) for v in m.group(1).split()]) for m in re.finditer(
            r'<joint name="%s_sole_skin_\d+_fixed_joint" type="fixed">\s*<origin xyz="([^"]+)"' % side, text)]
        p = np.array(pts) - np.array([0.0035, 0.0, 0.0145])
        p[:, 1] *= -1.0  # roll pi: y and z flip
        boxes[side] = (p[:, 0].min(), p[:, 0].max(), p[:, 1].min(), p[:, 1].max())
    return boxes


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
    return lower[:-1] + upper[:-1]  # counter-clockwise


def signed_margin(poly, q):
    """Distance from q to the polygon's boundary, positive inside."""
    best, inside = np.inf, True
    for i in range(len(poly)):
        a, b = np.array(poly[i]), np.array(poly[(i + 1) % len(poly)])
        ab, aq = b - a, q - a
        if ab[0] * aq[1] - ab[1] * aq[0] < 0:
            inside = False
        s = np.clip(np.dot(aq, ab) / np.dot(ab, ab), 0.0, 1.0)
        best = min(best, np.linalg.norm(aq - s * ab))
    return best if inside else -best


def main():
    mat = sys.argv[1] if len(sys.argv) > 1 else os.path.join(DATA, "walking.mat")
    f = h5py.File(mat, "r")
    t = np.array(f["estimatorJointsTime"])[0]
    t = t - t[0]
    fz = {"l": np.array(f["lfForceZ"])[0], "r": np.array(f["rfForceZ"])[0]}
    pos = {"l": np.array(f["lfPos"]), "r": np.array(f["rfPos"])}
    rot = {"l": np.array(f["lfRot"]), "r": np.array(f["rfRot"])}
    boxes = sole_boxes(os.path.join(os.path.dirname(mat), "model.urdf"))
    contact, intervals = {}, {}
    for side in "lr":
        contact[side], intervals[side] = schmitt(t, fz[side])
    n = len(t)
    zmp = np.full((n, 2), np.nan)
    margin = np.full(n, np.nan)
    for k in range(n):
        feet = [s for s in "lr" if contact[s][k]]
        if not feet:
            continue
        w = np.array([fz[s][k] for s in feet])
        p = np.array([pos[s][:2, k] for s in feet])
        zmp[k] = (w[:, None] * p).sum(axis=0) / w.sum()
        corners = []
        for s in feet:
            x0, x1, y0, y1 = boxes[s]
            R = rpy_matrix(*rot[s][:, k])
            for cx, cy in ((x0, y0), (x1, y0), (x1, y1), (x0, y1)):
                corners.append((pos[s][:, k] + R @ np.array([cx, cy, 0.0]))[:2])
        margin[k] = signed_margin(hull(np.array(corners)), zmp[k])
    with open(os.path.join(HERE, "icub_reference.csv"), "w") as out:
        out.write("# icub_reference.py on walking.mat: every 5th stamp; t from the first stamp [s]\n")
        out.write("t,left_contact,right_contact,zmp_x,zmp_y,left_x,left_y,right_x,right_y\n")
        for k in range(0, n, 5):
            out.write("%.9f,%d,%d,%.9f,%.9f,%.9f,%.9f,%.9f,%.9f\n" % (
                t[k], contact["l"][k], contact["r"][k], zmp[k, 0], zmp[k, 1], pos["l"][0, k], pos["l"][1, k], pos["r"][0, k],
                pos["r"][1, k]))
    with open(os.path.join(HERE, "icub_reference_summary.csv"), "w") as out:
        out.write("# icub_reference.py on walking.mat: contact intervals [begin, end) as stamps, least net-ZMP margin\n")
        out.write("what,foot,begin_s,end_s,value\n")
        for side, name in (("l", "left"), ("r", "right")):
            for b, e in intervals[side]:
                out.write("contact,%s,%.9f,%.9f,\n" % (name, t[b], t[min(e, n - 1)]))
        k = int(np.nanargmin(margin))
        out.write("least_margin,,%.9f,,%.9f\n" % (t[k], margin[k]))
    print("contacts: left %d, right %d; least margin %.4f m at t = %.3f s" % (
        len(intervals["l"]), len(intervals["r"]), margin[k], t[k]))


if __name__ == "__main__":
    main()
