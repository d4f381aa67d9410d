#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""Triangle meshes of the benchmark drum for LIGGGHTS (ASCII STL, SI units).

drum_cylinder.stl: the mantle, radius R, y from 0 to L, `around` facets around the axis
                   and one ring of facets per ~6 mm of length; normals face the axis.
drum_plate.stl:    a square end plate in the plane y = 0 (normal +y), used at both ends.

usage: drum_meshes.py LENGTH OUTDIR [RADIUS=0.027] [AROUND=240]
"""
import math
import os
import sys


def write_triangle(out, p, q, r):
    u = [q[k] - p[k] for k in range(3)]
    v = [r[k] - p[k] for k in range(3)]
    n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
    size = math.sqrt(sum(c * c for c in n))
    out.write("facet normal {:.6e} {:.6e} {:.6e}\n outer loop\n".format(*(c / size for c in n)))
    for vertex in (p, q, r):
        out.write("  vertex {:.10e} {:.10e} {:.10e}\n".format(*vertex))
    out.write(" endloop\nendfacet\n")


def main():
    length = float(sys.argv[1])
    folder = sys.argv[2]
    radius = float(sys.argv[3]) if len(sys.argv) > 3 else 0.027
    around = int(sys.argv[4]) if len(sys.argv) > 4 else 240
    rings = max(1, round(length / 0.006))
    count = 0
    with open(os.path.join(folder, "drum_cylinder.stl"), "w") as out:
        out.write("solid drum_cylinder\n")
        for k in range(rings):
            ya, yb = length * k / rings, length * (k + 1) / rings
            for j in range(around):
                a, b = 2 * math.pi * j / around, 2 * math.pi * (j + 1) / around
                pa = (radius * math.cos(a), ya, radius * math.sin(a))
                pb = (radius * math.cos(b), ya, radius * math.sin(b))
                qa = (radius * math.cos(a), yb, radius * math.sin(a))
                qb = (radius * math.cos(b), yb, radius * math.sin(b))
                # Counter-clockwise seen from the axis, so the normal points inward.
                write_triangle(out, pa, pb, qb)
                write_triangle(out, pa, qb, qa)
                count += 2
        out.write("endsolid drum_cylinder\n")
    half = radius + 0.0012
    with open(os.path.join(folder, "drum_plate.stl"), "w") as out:
        out.write("solid drum_plate\n")
        c = [(-half, 0.0, -half), (half, 0.0, -half), (half, 0.0, half), (-half, 0.0, half)]
        write_triangle(out, c[0], c[2], c[1])
        write_triangle(out, c[0], c[3], c[2])
        out.write("endsolid drum_plate\n")
    print("drum_cylinder.stl: %d triangles (R %g m, L %g m); drum_plate.stl: 2 triangles" % (count, radius, length))


if __name__ == "__main__":
    main()
