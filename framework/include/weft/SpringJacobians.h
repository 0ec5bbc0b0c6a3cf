#pragma once
// The derivatives of the report's spring force over the cloth's springs (cloth.springs), as
// ForceJacobian pairs: what the `springs` force adds, and what an implicit integrator adds
// for a spring source (SpringSource.h) that has no derivatives of its own.

#include <weft/ForceJacobian.h>

namespace weft {

struct Cloth;

// Adds one pair per spring, with stiffness stiffnessScale * k and damping dampingScale * c,
// at the cloth's current state; jacobian.definite chooses the definite form
// (SpringJacobians.cpp gives the derivatives). Bit-identical for any thread count.
void addSpringJacobians(const Cloth& cloth, double stiffnessScale, double dampingScale, int threads,
                        ForceJacobian& jacobian);

}  // namespace weft
