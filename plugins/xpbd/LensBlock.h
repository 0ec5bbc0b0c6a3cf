#pragma once
// Tethers::nearestInLens for a block of particles that share both anchors (in either order:
// which one is a particle's nearer depends on the side of the cloth it is on), side by side.
//
// In a hanging cloth most particles near the pins reach the end of their tethers at every
// substep, and one particle at a time the lens' tests are branches that the processor cannot
// predict and divisions and square roots that wait for each other (about 27 cycles a
// particle). Here the block's coordinates and tether lengths are arrays (structure of
// arrays), and every lane computes all three answers (on either sphere, on the circle where
// they meet) and keeps the one the lens' tests pick, so that the compiler vectorises the loops.
//
// Each lane's answer is nearestInLens's, bit for bit: the same operations in the same order,
// sums of three terms grouped as Eigen groups them, x0 + (x1 + x2). Which particles a caller
// projects here or one at a time therefore never changes a result. Lanes where the spheres do
// not meet in a circle (one ball inside the other, balls that only touch) or where the pins
// are further apart than both tethers reach are marked for the scalar code instead.

#include "Tethers.h"

#include <weft/Types.h>

#include <cstddef>

namespace weft::xpbd {

// Whether x sqrt(d2) <= y (d2 >= 0), by the signs and the squares, without the root; without
// branches, so that it vectorises in LensBlock::project, and the same test in nearestInLens.
inline bool timesRootAtMost(Real x, Real d2, Real y) {
    const Real lhs = x * x * d2, rhs = y * y;
    const bool up = y >= Real(0), negative = x <= Real(0);
    return (negative & (up | (lhs >= rhs))) | (!negative & up & (lhs <= rhs));
}

struct LensBlock {
    static constexpr std::size_t kSize = 64;

    // Each particle's position and the rest lengths of its first and second tether: to the
    // block's anchors a and b, or to b and a where `swapped`.
    alignas(64) Real x[kSize], y[kSize], z[kSize];
    alignas(64) Real ra[kSize], rb[kSize];
    alignas(64) unsigned char swapped[kSize];
    // Set by findOutside: beyond either tether (as Tethers::projectRange decides it).
    alignas(64) unsigned char outside[kSize];
    // Set by project: the lanes it left alone, for nearestInLens's other cases.
    alignas(64) unsigned char needsScalar[kSize];

    // Marks the particles beyond either tether; returns how many there are.
    std::size_t findOutside(const Vec3& a, const Vec3& b);
    // Moves every lane onto the nearest point of the lens (a lane within both tethers moves
    // nowhere), but for the lanes it marks needsScalar. The axis is the line from a to b, of
    // positive length; a swapped lane's is its reverse (-u: the same bits as measuring it
    // from b to a).
    void project(const Vec3& a, const Vec3& b, const Tethers::Axis& axis);
};

}  // namespace weft::xpbd
