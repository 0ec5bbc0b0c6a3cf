#pragma once
// Linearised backward Euler after Baraff and Witkin (1998, "Large Steps in Cloth
// Simulation"). Each substep of h solves
//     (M - h df/dv - h^2 df/dx) dv = h (f + h df/dx v)
// for the velocity change, with the forces' derivatives (Force::addJacobians; a spring source
// without them gets the report's spring derivatives with its scales, SpringJacobians.h; any
// other force without them counts as constant), by the filtered conjugate gradient of
// BlockSystem; then
//     v += dv (times exp(-damping_rate h)),   x += h v.
// f is every force plus m a for the cloth's uniform acceleration (gravity). Pinned particles
// keep dv = 0 through the filter. Stiff springs that would need a thousand explicit steps a
// second stay stable at h = 1/60 s: the method damps what it cannot resolve. Constraints
// and colliders run after each substep, as for the explicit integrators.

#include "BlockSystem.h"

#include <weft/ForceJacobian.h>
#include <weft/Integrator.h>

#include <vector>

namespace weft::implicit_euler {

class ImplicitEuler final : public Integrator {
public:
    ImplicitEuler();

    void step(const StepContext& context, Cloth& cloth) override;

    // The conjugate gradient of the last substep.
    const BlockSystem::Result& lastSolve() const { return last_; }

private:
    double tolerance_ = 1e-4;
    int maxIterations_ = 200;
    double dampingRate_ = 0;

    ForceJacobian jacobian_;
    BlockSystem system_;
    std::vector<Vec3d> rhs_, dv_;
    BlockSystem::Result last_;
};

}  // namespace weft::implicit_euler
