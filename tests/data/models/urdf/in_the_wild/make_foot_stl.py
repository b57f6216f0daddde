#!/usr/bin/env python3
"""Writes foot_sole.stl for wild_biped.urdf: a binary STL of a 200 x 100 x 30 mm block (in
millimetres, as CAD exports are; the URDF scales it by 0.001) whose bottom face is at z = -30 mm,
spanning x -80..120 mm and y -55..45 mm (centre 20, -5), plus a 10 mm wide strip 5 mm above the
bottom past the toe, which is not part of the footprint (vertices within 1 mm of the lowest are).
Run: /usr/bin/python3 make_foot_stl.py (writes beside itself)."""
import os
import struct

x0, x1, y0, y1, z0, z1 = -80.0, 120.0, -55.0, 45.0, -30.0, 0.0


def quad(a, b, c, d):
    return [(a, b, c), (a, c, d)]


def block():
    p = lambda x, y, z: (x, y, z)
    c = [p(x0, y0, z0), p(x1, y0, z0), p(x1, y1, z0), p(x0, y1, z0),
         p(x0, y0, z1), p(x1, y0, z1), p(x1, y1, z1), p(x0, y1, z1)]
    faces = []
    faces += quad(c[0], c[3], c[2], c[1])  # bottom, facing -z
    faces += quad(c[4], c[5], c[6], c[7])  # top
    faces += quad(c[0], c[1], c[5], c[4])
    faces += quad(c[1], c[2], c[6], c[5])
    faces += quad(c[2], c[3], c[7], c[6])
    faces += quad(c[3], c[0], c[4], c[7])
    # A ridge at the toe, 5 mm above the bottom: not part of the footprint (kFootprintBand = 1 mm).
    r = [p(x1, y0, z0 + 5.0), p(x1 + 10.0, y0, z0 + 5.0), p(x1 + 10.0, y1, z0 + 5.0), p(x1, y1, z0 + 5.0)]
    faces += quad(r[0], r[1], r[2], r[3])
    return faces


def main():
    faces = block()
    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "foot_sole.stl")
    with open(out, "wb") as f:
        f.write(b"zmpkit test foot".ljust(80, b" "))
        f.write(struct.pack("<I", len(faces)))
        for tri in faces:
            f.write(struct.pack("<3f", 0.0, 0.0, 0.0))
            for v in tri:
                f.write(struct.pack("<3f", *v))
            f.write(struct.pack("<H", 0))


if __name__ == "__main__":
    main()
