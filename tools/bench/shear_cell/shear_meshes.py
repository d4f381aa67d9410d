#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""Triangle meshes of the ring shear cell for LIGGGHTS (ASCII STL, SI units).

shear_trough.stl: the annular floor at z = 0 between RI and RO (normal +z), the inner wall at RI
                  (normal +r) and the outer wall at RO (normal -r) up to the wall height, and the
                  radial floor bars as closed boxes (outward normals), the first centred on +x.
shear_lid.stl:    the lid in its own frame: the annulus z = 0 between RI + gap and RO - gap facing
                  down (normal -z) and its bars as closed boxes from z = -bar height to 0, centred
                  half a bar pitch off the floor bars. The deck moves it to its height.

Every face's normal points into the bulk side (the side the particles are on). Bars are boxes
of constant tangential width from the inner to the outer radius.

usage: shear_meshes.py OUTDIR [--bars N] [--around N] [--facet M] [--ri M] [--ro M] [--wall-height M]
                              [--bar-width M] [--bar-height M] [--gap M] [--open-bars]
"""
import argparse
import math
import os


class StlWriter:
    def __init__(self, path, name):
        self.out = open(path, "w")
        self.name = name
        self.count = 0
        self.out.write("solid %s\n" % name)

    def triangle(self, p, q, r, want=None):
        """One facet; with `want` (a direction), the vertex order is chosen so that the facet's
        right-handed normal points along it."""
        u = [q[k] - p[k] for k in range(3)]
        v = [r[k] - p[k] for k in range(3)]
        n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
        size = math.sqrt(sum(c * c for c in n))
        if size == 0.0:
            raise ValueError("degenerate triangle %r %r %r" % (p, q, r))
        if want is not None and sum(n[k] * want[k] for k in range(3)) < 0.0:
            q, r = r, q
            n = [-c for c in n]
        self.out.write("facet normal {:.6e} {:.6e} {:.6e}\n outer loop\n".format(*(c / size for c in n)))
        for vertex in (p, q, r):
            self.out.write("  vertex {:.10e} {:.10e} {:.10e}\n".format(*vertex))
        self.out.write(" endloop\nendfacet\n")
        self.count += 1

    def quad(self, a, b, c, d, want):
        """The planar quadrilateral a-b-c-d (in order around it) as two facets."""
        self.triangle(a, b, c, want)
        self.triangle(a, c, d, want)

    def close(self):
        self.out.write("endsolid %s\n" % self.name)
        self.out.close()


def polar(r, angle, z):
    return (r * math.cos(angle), r * math.sin(angle), z)


def annulus(stl, r_in, r_out, z, around, want, facet):
    """Flat annulus at height z, `around` sectors, one ring of facets per `facet` of width."""
    rings = max(1, round((r_out - r_in) / facet))
    for i in range(rings):
        ra = r_in + (r_out - r_in) * i / rings
        rb = r_in + (r_out - r_in) * (i + 1) / rings
        for j in range(around):
            a, b = 2 * math.pi * j / around, 2 * math.pi * (j + 1) / around
            stl.quad(polar(ra, a, z), polar(rb, a, z), polar(rb, b, z), polar(ra, b, z), want)


def mantle(stl, radius, z0, z1, around, inward, facet):
    """Cylinder wall of `radius` from z0 to z1, one ring of facets per `facet` of height;
    normals towards the axis when `inward`."""
    rings = max(1, round((z1 - z0) / facet))
    for i in range(rings):
        za = z0 + (z1 - z0) * i / rings
        zb = z0 + (z1 - z0) * (i + 1) / rings
        for j in range(around):
            a, b = 2 * math.pi * j / around, 2 * math.pi * (j + 1) / around
            mid = 0.5 * (a + b)
            sign = -1.0 if inward else 1.0
            want = (sign * math.cos(mid), sign * math.sin(mid), 0.0)
            stl.quad(polar(radius, a, za), polar(radius, b, za), polar(radius, b, zb), polar(radius, a, zb), want)


def bar(stl, angle, r_in, r_out, half_width, z0, z1, faces):
    """A radial box centred on `angle`: r from r_in to r_out, tangential half width, z0 to z1.
    `faces` names the faces written among bottom, top, side-, side+, inner, outer; normals
    point out of the box."""
    er = (math.cos(angle), math.sin(angle), 0.0)
    et = (-math.sin(angle), math.cos(angle), 0.0)

    def corner(r, s, z):
        return (r * er[0] + s * et[0], r * er[1] + s * et[1], z)

    w = half_width
    neg = lambda v: tuple(-c for c in v)
    if "bottom" in faces:
        stl.quad(corner(r_in, -w, z0), corner(r_out, -w, z0), corner(r_out, w, z0), corner(r_in, w, z0), (0, 0, -1))
    if "top" in faces:
        stl.quad(corner(r_in, -w, z1), corner(r_out, -w, z1), corner(r_out, w, z1), corner(r_in, w, z1), (0, 0, 1))
    if "side-" in faces:
        stl.quad(corner(r_in, -w, z0), corner(r_out, -w, z0), corner(r_out, -w, z1), corner(r_in, -w, z1), neg(et))
    if "side+" in faces:
        stl.quad(corner(r_in, w, z0), corner(r_out, w, z0), corner(r_out, w, z1), corner(r_in, w, z1), et)
    if "inner" in faces:
        stl.quad(corner(r_in, -w, z0), corner(r_in, w, z0), corner(r_in, w, z1), corner(r_in, -w, z1), neg(er))
    if "outer" in faces:
        stl.quad(corner(r_out, -w, z0), corner(r_out, w, z0), corner(r_out, w, z1), corner(r_out, -w, z1), er)


def main():
    parser = argparse.ArgumentParser(description="STL meshes of the ring shear cell (trough and lid).")
    parser.add_argument("outdir")
    parser.add_argument("--bars", type=int, default=16, help="bars on the floor and on the lid (16)")
    parser.add_argument("--around", type=int, default=64, help="facets around the circumference (64)")
    parser.add_argument("--facet", type=float, default=0.032,
                        help="longest radial (floor, lid) or vertical (walls) facet edge [m] (0.032: one ring)")
    parser.add_argument("--ri", type=float, default=0.016, help="inner radius [m] (0.016)")
    parser.add_argument("--ro", type=float, default=0.032, help="outer radius [m] (0.032)")
    parser.add_argument("--wall-height", type=float, default=0.030, help="side wall height [m] (0.030)")
    parser.add_argument("--bar-width", type=float, default=0.002, help="tangential bar width [m] (0.002)")
    parser.add_argument("--bar-height", type=float, default=0.003, help="bar height [m] (0.003)")
    parser.add_argument("--gap", type=float, default=0.0002, help="radial lid clearance at each wall [m] (0.0002)")
    parser.add_argument("--open-bars", action="store_true",
                        help="leave out the bar faces that lie on the floor or the lid")
    a = parser.parse_args()
    if not (0 < a.ri < a.ro) or a.bars < 0 or a.around < 8:
        parser.error("need 0 < ri < ro, bars >= 0, around >= 8")
    os.makedirs(a.outdir, exist_ok=True)
    half = 0.5 * a.bar_width
    all_faces = {"bottom", "top", "side-", "side+", "inner", "outer"}

    trough = StlWriter(os.path.join(a.outdir, "shear_trough.stl"), "shear_trough")
    annulus(trough, a.ri, a.ro, 0.0, a.around, (0, 0, 1), a.facet)
    mantle(trough, a.ri, 0.0, a.wall_height, a.around, False, a.facet)
    mantle(trough, a.ro, 0.0, a.wall_height, a.around, True, a.facet)
    faces = all_faces - ({"bottom"} if a.open_bars else set())
    for k in range(a.bars):
        bar(trough, 2 * math.pi * k / a.bars, a.ri, a.ro, half, 0.0, a.bar_height, faces)
    trough.close()

    lid = StlWriter(os.path.join(a.outdir, "shear_lid.stl"), "shear_lid")
    r_in, r_out = a.ri + a.gap, a.ro - a.gap
    annulus(lid, r_in, r_out, 0.0, a.around, (0, 0, -1), a.facet)
    faces = all_faces - ({"top"} if a.open_bars else set())
    for k in range(a.bars):
        bar(lid, 2 * math.pi * (k + 0.5) / a.bars, r_in, r_out, half, -a.bar_height, 0.0, faces)
    lid.close()

    area = math.pi * (a.ro ** 2 - a.ri ** 2)
    print("shear_trough.stl: %d triangles; shear_lid.stl: %d triangles; %d bars each; "
          "shear area %.4e m^2, torque arm 2(ro^3-ri^3)/(3(ro^2-ri^2)) = %.5f m"
          % (trough.count, lid.count, a.bars, area, 2 * (a.ro ** 3 - a.ri ** 3) / (3 * (a.ro ** 2 - a.ri ** 2))))


if __name__ == "__main__":
    main()
