// SPDX-License-Identifier: Apache-2.0
#pragma once
// Triangle meshes built in code: quads, closed boxes, annuli, faceted tubes and radial bars, the
// parts of a ring shear cell's trough and lid (and of the mesh tests). Every builder appends to
// a mesh in its own frame; the facet normal (b - a) x (c - a) points to the particles' side.
#include "libdem/walls/TriangleMesh.h"

namespace powdertwin::dem {

// Two triangles a-b-c and a-c-d.
void addQuad(TriangleMesh& m, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);
// A closed box with outward normals (one-sided facets).
void addBox(TriangleMesh& m, const Vec3& lo, const Vec3& hi);
// A box-shaped bar turned by angle (rad) about +z through the origin, extending radially from
// rIn to rOut, tangential width w, from z0 to z1.
void addRadialBar(TriangleMesh& m, double angle, double rIn, double rOut, double w, double z0, double z1);
// An annulus rIn..rOut in the plane z, `segments` around, normal +z (up) or -z (down).
void addAnnulus(TriangleMesh& m, double rIn, double rOut, double z, int segments, bool up);
// A faceted cylinder of radius r about +z from z0 to z1, normals towards the axis (inward) or away.
void addTube(TriangleMesh& m, double r, double z0, double z1, int segments, bool inward);

}  // namespace powdertwin::dem
