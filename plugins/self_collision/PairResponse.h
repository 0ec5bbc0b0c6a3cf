#pragma once
// How a pair of primitives in contact is pushed apart, and the friction between them.
//
// A vertex-face or edge-edge pair is four particles with weights such that the separation
// vector r = sum_k weight[k] x[k] runs from the point of the second primitive (the face, or
// the second edge) to the point of the first (the vertex, or the first edge): for a vertex p
// over face (a, b, c) with barycentric weights (u, v, w), the weights are (1, -u, -v, -w);
// for edges p0-p1 and q0-q1 with parameters s and t, (1 - s, s, -(1 - t), -t). Moving
// particle k by weight[k] invMass[k] lambda n changes r by (sum_k weight[k]^2 invMass[k])
// lambda n: the mass-weighted correction of position based dynamics, in which a particle of
// inverse mass 0 (pinned, or held by SolidSupport) never moves.

#include <weft/Types.h>

#include <span>
#include <vector>

namespace weft::self_collision {

struct PairContact {
    Index particle[4] = {0, 0, 0, 0};
    double weight[4] = {0, 0, 0, 0};
    Vec3d normal = Vec3d::UnitY();  // unit: the side the first primitive belongs on
    // The inverse masses the response gives the particles (SolidSupport::weigh).
    double inverseMass[4] = {0, 0, 0, 0};
};

// n . r at positions x.
double separation(const PairContact& contact, std::span<const Vec3> x);

// Moves the pair's free particles along the normal so that the separation grows by depth.
// Returns false, moving nothing, when every particle of the pair is pinned.
bool pushApart(const PairContact& contact, double depth, std::vector<Vec3>& x);

// Coulomb friction on the tangential part of the pair's relative motion over the substep
// (from start to x), after a normal correction of `depth`: a tangential slip shorter than
// mu depth is removed (the layers stick), a longer one is shortened by mu depth.
void applyFriction(const PairContact& contact, double depth, double mu, std::span<const Vec3> start,
                   std::vector<Vec3>& x);

}  // namespace weft::self_collision
