#pragma once
// Continuous collision detection for one vertex-face or edge-edge pair moving along straight
// lines over a substep (Provot 1997; Bridson, Fedkiw, Anderson 2002, section 4).
//
// The four points can only touch when they are coplanar: with every point moving linearly in
// the substep's time t in [0, 1], the coplanarity condition (x1 - x0) x (x2 - x0) . (x3 - x0)
// = 0 is a cubic in t. Its roots in [0, 1] are found in double, by bisection on the pieces
// between its extrema where it is monotone, and at each root, at each extremum and at the end
// the true distance between the primitives is measured: closer than `gap` is a hit. The test
// is conservative, as Bridson's is: a pair that comes within the tiny gap counts as colliding,
// which absorbs the rounding of the roots. When the cubic vanishes to rounding (motion within
// one plane, parallel edges), its roots mean nothing; the test then advances conservatively
// in time instead (Mirtich 1996): the distance cannot shrink faster than the largest relative
// speed of the points, so it steps by (distance - gap / 2) / speed until the pair comes within
// the gap or the substep ends, and a pair that takes too many steps counts as a hit.
//
// A pair that starts within the gap (already in contact) counts as colliding only if it also
// ends within the gap of the side it started on: the response then pushes it back to that side.

#include "PairResponse.h"

#include <weft/Types.h>

namespace weft::self_collision {

// Positions of the four particles of a pair at the start and the end of the substep: vertex
// p, face a, b, c, or edges p0-p1, q0-q1, in that order.
struct PairMotion {
    Vec3d start[4];
    Vec3d end[4];
};

// The first time a pair comes within the gap: the contact's weights are those of the nearest
// points then, and its normal the side the first primitive came from.
struct Impact {
    double time = 0;
    double weight[4] = {0, 0, 0, 0};
    Vec3d normal = Vec3d::UnitY();
};

bool vertexFaceImpact(const PairMotion& motion, double gap, Impact& impact);
bool edgeEdgeImpact(const PairMotion& motion, double gap, Impact& impact);

}  // namespace weft::self_collision
