#pragma once
// Whether a cloth's triangles enclose a volume, and how much. A surface encloses one when it
// is closed and oriented: every edge is shared by exactly two triangles that run along it in
// opposite directions, as the faces of a pillow or a balloon do. Then the divergence theorem
// gives the volume from the triangles alone,
//     V = 1/6 sum over triangles (x_a - o) . ((x_b - o) x (x_c - o)),
// whatever the point o (taken near the cloth, for precision); V is positive when the
// triangles turn counter-clockwise seen from outside (their normals point out) and negative
// when they all turn the other way.

#include <weft/Cloth.h>

#include <string>

namespace weft::pressure {

// Empty when the triangles form closed, consistently oriented surfaces; otherwise what is
// wrong, naming the first edge at fault and how many are.
std::string closedSurfaceProblem(const TriangleArrays& triangles);

// The signed volume enclosed by the cloth's triangles, m^3 (meaningful for a closed surface).
double signedVolume(const Cloth& cloth);

}  // namespace weft::pressure
