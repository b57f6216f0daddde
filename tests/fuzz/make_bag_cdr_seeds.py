#!/usr/bin/env python3
"""Writes tests/fuzz/seeds/bag_cdr: seeds of fuzz_bag_cdr, each a ros2msg definition, a NUL byte and
one CDR message laid out by hand with struct (the offsets are XCDR1's: each value aligned to its
size, counted from after the 4-byte encapsulation header). Run from the project root."""
import os
import struct

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "seeds", "bag_cdr")


def seed(name, definition, body, kind=1):
    with open(os.path.join(OUT, name), "wb") as f:
        f.write(definition.encode() + b"\0" + bytes([0, kind, 0, 0]) + body)


def main():
    os.makedirs(OUT, exist_ok=True)
    aligned = "uint8 a\nfloat64 b\nint16 c\nstring s\nuint32[] seq\n"
    # a at 0, padding to 8, b at 8, c at 16, s at 20 (length 3, "hi\0"), seq at 28 (count 2, 32, 36)
    seed("aligned_le", aligned, struct.pack("<B7xdh2xI3sxI2I", 0x11, -2.5, -300, 3, b"hi\0", 2, 7, 4000000000))
    seed("aligned_be", aligned, struct.pack(">B7xdh2xI3sxI2I", 0x11, -2.5, -300, 3, b"hi\0", 2, 7, 4000000000), kind=0)
    sep = "=" * 80
    wrench = (f"std_msgs/Header header\ngeometry_msgs/Wrench wrench\n{sep}\nMSG: std_msgs/Header\n"
              f"builtin_interfaces/Time stamp\nstring frame_id\n{sep}\nMSG: geometry_msgs/Wrench\n"
              f"Vector3 force\nVector3 torque\n{sep}\nMSG: geometry_msgs/Vector3\nfloat64 x\nfloat64 y\nfloat64 z\n")
    seed("wrench_stamped", wrench, struct.pack("<iII8s6d", 12, 500000000, 8, b"lfoot_s\0", 1.0, -2.0, 300.5, 0.25, -0.5, 0.0))
    seed("bounded", "float64[<=4] f\nstring<=8 mode\nbool[2] flags\n",
         struct.pack("<I4x3dI5sBB", 3, 1.0, 2.0, 3.0, 5, b"walk\0", 1, 0))


if __name__ == "__main__":
    main()
