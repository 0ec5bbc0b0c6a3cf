#pragma once
// The per-particle stages of xpbd's substep, the prediction and the velocities from the
// motion, over flat arrays of floats (each particle's x, y and z in turn) that the compiler
// vectorises. A pinned particle (inverse mass 0) is kept as it is by a select, not a branch:
// one at a time, the branch and Eigen's three-float vectors left these loops scalar, at 4 to 6
// cycles a particle. The results are those of the formulas one particle at a time, to the bit.

#include <weft/Types.h>

#include <cstddef>

namespace weft::xpbd {

// For each particle p of [begin, end): previous[p] = x[p]; then, if it is free,
// v[p] += h (invMass[p] force[p] + g) and x[p] += h v[p]; if it is pinned, v[p] = 0 and x[p]
// keeps its value, written back all the same (no other thread may read it meanwhile).
void predictParticles(Real h, const Vec3& g, const Real* invMass, const Vec3* force, Vec3* x,
                      Vec3* v, Vec3* previous, std::size_t begin, std::size_t end);

// For each free particle p of [begin, end): v[p] = (x[p] - previous[p]) * scale. A pinned
// particle's velocity keeps its value, written back as well.
void velocitiesFromMotion(Real scale, const Real* invMass, const Vec3* x, const Vec3* previous,
                          Vec3* v, std::size_t begin, std::size_t end);

}  // namespace weft::xpbd
