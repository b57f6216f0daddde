#!/usr/bin/python3
"""Writes the small MATLAB v7.3 fixtures of tests/io/mat_importer_test.cpp with h5py (an
independent writer: MATLAB's own layout, as MATLAB and robometry write it: a 512-byte MAT header
before the HDF5 superblock, MATLAB_class attributes, char arrays as uint16, cells as object
references into "#refs#", dimensions reversed against MATLAB's).
Usage: /usr/bin/python3 tests/data/matlab/make_fixtures.py   (rewrites the .mat files beside it)
"""
import os

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
HEADER = b"MATLAB 7.3 MAT-file, Platform: GLNXA64, Created by: zmpkit tests/data/matlab/make_fixtures.py HDF5 schema 1.00 ."


def mat_file(name):
    return h5py.File(os.path.join(HERE, name), "w", userblock_size=512, track_order=False)


def finish(name):
    # The MAT header: 116 bytes of text, 8 of subsystem offset, version 0x0200, endian "IM".
    with open(os.path.join(HERE, name), "r+b") as f:
        f.write(HEADER.ljust(116, b" ") + b"\0" * 8 + b"\x00\x02" + b"IM")


def double(group, name, matlab_array):
    """A MATLAB double array (given in MATLAB's shape) stored as MATLAB does: dims reversed."""
    a = np.asarray(matlab_array, dtype=np.float64)
    d = group.create_dataset(name, data=a.T)
    d.attrs["MATLAB_class"] = np.bytes_("double")
    return d


def char(group, name, text):
    d = group.create_dataset(name, data=np.array([[ord(c)] for c in text], dtype=np.uint16))  # MATLAB 1 x L
    d.attrs["MATLAB_class"] = np.bytes_("char")
    d.attrs["MATLAB_int_decode"] = np.int32(2)
    return d


def cell(f, group, name, texts):
    """A MATLAB k x 1 cell of char arrays: references to datasets in #refs#."""
    refs = f.require_group("#refs#")
    targets = []
    for text in texts:
        key = "r%d" % len(refs)
        targets.append(char(refs, key, text).ref)
    d = group.create_dataset(name, data=np.array([targets], dtype=h5py.ref_dtype))  # h5py (1, k) = MATLAB k x 1
    d.attrs["MATLAB_class"] = np.bytes_("cell")
    return d


def struct(group, name):
    g = group.create_group(name)
    g.attrs["MATLAB_class"] = np.bytes_("struct")
    return g


def signal(f, group, name, t, values, names=None, strings=False):
    """A YARP logger signal: data k x 1 x N, timestamps 1 x N, elements_names a cell (or fixed-length HDF5 strings)."""
    s = struct(group, name)
    v = np.asarray(values, dtype=np.float64)  # k x N
    double(s, "data", v.reshape(v.shape[0], 1, v.shape[1]))
    double(s, "timestamps", np.asarray(t).reshape(1, -1))
    if names is not None:
        if strings:
            s.create_dataset("elements_names", data=np.array([n.encode() for n in names], dtype="S8"))  # fixed-length
        else:
            cell(f, s, "elements_names", names)
    return s


def main():
    t = 1.7e9 + 0.01 * np.arange(6)  # Unix time, 100 Hz
    k = np.arange(6)
    # The logger layout: nested signals, description_list, elements_names as a cell and as strings.
    with mat_file("yarp_logger.mat") as f:
        root = struct(f, "robot_logger_device")
        cell(f, root, "description_list", ["hip", "knee", "ankle"])
        joints = struct(root, "joints_state")
        signal(f, joints, "positions", t, [0.1 * k, 0.2 * k, 0.3 * k], names=["hip", "knee", "ankle"])
        signal(f, joints, "velocities", t, [np.full(6, 0.1), np.full(6, 0.2), np.full(6, 0.3)])  # named by description_list
        fts = struct(root, "FTs")
        signal(f, fts, "l_foot_ft", t[::2], [k[::2] * 1.0 + i for i in range(6)],
               names=["fx", "fy", "fz", "tx", "ty", "tz"], strings=True)  # its own stamps, 50 Hz
        deep = struct(struct(struct(root, "cartesian"), "left"), "foot")
        signal(f, deep, "position", t, [k * 0.01, k * 0.0, k * 0.0 + 0.05])
        char(root, "yarp_robot_name", "testbot")
    finish("yarp_logger.mat")
    # A signal without timestamps: an error naming its group.
    with mat_file("yarp_no_timestamps.mat") as f:
        root = struct(f, "robot_logger_device")
        s = struct(struct(root, "joints_state"), "positions")
        double(s, "data", np.zeros((2, 1, 4)))
    finish("yarp_no_timestamps.mat")
    # Time going back at the 4th sample: an error naming the dataset and the sample.
    with mat_file("yarp_time_back.mat") as f:
        root = struct(f, "robot_logger_device")
        signal(f, struct(root, "joints_state"), "positions", [0.0, 0.01, 0.02, 0.015, 0.03], [np.zeros(5)], names=["hip"])
    finish("yarp_time_back.mat")
    # Plain MATLAB arrays for a manifest's datasets: N x k and k x N, a square one, a time in ms.
    n = 5
    with mat_file("plain_arrays.mat") as f:
        double(f, "time_ms", (1000.0 + 10.0 * np.arange(n)).reshape(1, n))        # MATLAB 1 x 5
        double(f, "p_rows", np.column_stack([np.arange(n), 10 + np.arange(n), 20 + np.arange(n)]))  # MATLAB 5 x 3
        double(f, "p_cols", np.vstack([np.arange(n), 10 + np.arange(n), 20 + np.arange(n)]))        # MATLAB 3 x 5
        double(f, "square", np.arange(n * n).reshape(n, n))                      # MATLAB 5 x 5, row r = sample r
        double(f, "fz", (100.0 + np.arange(n)).reshape(n, 1))                    # MATLAB 5 x 1
        char(f, "note", "plain")
    finish("plain_arrays.mat")


if __name__ == "__main__":
    main()
