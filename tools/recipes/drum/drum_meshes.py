#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Writes the wall meshes of the 27 mm drum for the LIGGGHTS deck beside this file.

usage: drum_meshes.py LENGTH_M OUTDIR

  shell.stl  the cylindrical wall, radius 27 mm, axis along y, from a little before y = 0 to a
             little after y = LENGTH (so no particle can slip past its ends), 240 facets around;
  cap.stl    one flat square end plate in the plane y = 0 (the deck moves a copy to y = LENGTH).
Vertices lie on the radius; the facet midpoints are 2 um inside it (negligible at d = 2 mm).
"""
import math
import os
import sys

RADIUS = 0.027
AROUND = 240
OVERHANG = 0.001     # shell sticks out past each end plate
AXIAL_STEP = 0.006   # at most this long per axial band, keeps triangles well shaped
PLATE_HALF = RADIUS + 0.0015
PLATE_CELLS = 8


def facet(out, a, b, c):
    ux, uy, uz = (b[i] - a[i] for i in range(3))
    vx, vy, vz = (c[i] - a[i] for i in range(3))
    nx, ny, nz = uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx
    norm = math.sqrt(nx * nx + ny * ny + nz * nz) or 1.0
    out.append(f"  facet normal {nx / norm:.9e} {ny / norm:.9e} {nz / norm:.9e}\n    outer loop\n")
    for p in (a, b, c):
        out.append(f"      vertex {p[0]:.9e} {p[1]:.9e} {p[2]:.9e}\n")
    out.append("    endloop\n  endfacet\n")


def shell(length):
    y0, y1 = -OVERHANG, length + OVERHANG
    bands = max(1, math.ceil((y1 - y0) / AXIAL_STEP))
    ys = [y0 + (y1 - y0) * k / bands for k in range(bands + 1)]
    ring = [(RADIUS * math.cos(2 * math.pi * k / AROUND), RADIUS * math.sin(2 * math.pi * k / AROUND))
            for k in range(AROUND)]
    out = ["solid shell\n"]
    for j in range(bands):
        for k in range(AROUND):
            (xa, za), (xb, zb) = ring[k], ring[(k + 1) % AROUND]
            p00, p01 = (xa, ys[j], za), (xa, ys[j + 1], za)
            p10, p11 = (xb, ys[j], zb), (xb, ys[j + 1], zb)
            facet(out, p00, p10, p11)
            facet(out, p00, p11, p01)
    out.append("endsolid shell\n")
    return "".join(out)


def cap():
    step = 2 * PLATE_HALF / PLATE_CELLS
    out = ["solid cap\n"]
    for i in range(PLATE_CELLS):
        for j in range(PLATE_CELLS):
            x0, z0 = -PLATE_HALF + i * step, -PLATE_HALF + j * step
            a, b = (x0, 0.0, z0), (x0 + step, 0.0, z0)
            c, d = (x0 + step, 0.0, z0 + step), (x0, 0.0, z0 + step)
            facet(out, a, b, c)
            facet(out, a, c, d)
    out.append("endsolid cap\n")
    return "".join(out)


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    length = float(sys.argv[1])
    if not (0.001 <= length <= 1.0):
        sys.exit(f"drum_meshes.py: length {length} m outside 0.001..1")
    os.makedirs(sys.argv[2], exist_ok=True)
    for name, text in (("shell.stl", shell(length)), ("cap.stl", cap())):
        with open(os.path.join(sys.argv[2], name), "w") as f:
            f.write(text)


if __name__ == "__main__":
    main()
