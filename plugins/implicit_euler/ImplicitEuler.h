#pragma once
// Linearised backward Euler after Baraff and Witkin (1998, "Large Steps in Cloth
// Simulation"), or BDF2 as `method`. Each substep of h solves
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
//
// `method: bdf2` takes the second-order backward differentiation formula instead,
//     x1 = 4/3 x0 - 1/3 x_-1 + b v1,   v1 = 4/3 v0 - 1/3 v_-1 + b M^-1 f(x1, v1),   b = 2h/3,
// linearised about (x0, v0) like the Euler step: with dv = v1 - v0 it solves
//     (M - b df/dv - b^2 df/dx) dv = 1/3 M (v0 - v_-1) + b (f + df/dx (b v0 + (x0 - x_-1) / 3)),
// the same system as the Euler step's with h replaced by b. It is as stable (A-stable, and
// L-stable: the stiffest modes are still damped out), but damps a resolved oscillation of
// frequency w by a factor 1 - O((w h)^4) per step instead of 1 - O((w h)^2). Its first
// substep after an attach, a reset or a change of h, which has no state before it, is an
// Euler step.
//
// `preconditioner` chooses how the conjugate gradient is preconditioned: `spring_graph`
// (SpringGraphPreconditioner.h: a factored isotropic version of the stiff part, refactored
// only when it drifts) or `block_jacobi` (the diagonal blocks, as Baraff and Witkin do).

#include "BlockSystem.h"
#include "SpringGraphPreconditioner.h"

#include <weft/ForceJacobian.h>
#include <weft/Integrator.h>

#include <vector>

namespace weft::implicit_euler {

class ImplicitEuler final : public Integrator {
public:
    enum class Method { BackwardEuler, Bdf2 };
    enum class Preconditioner { SpringGraph, BlockJacobi };

    ImplicitEuler();

    void attach(Cloth& cloth) override;
    void step(const StepContext& context, Cloth& cloth) override;

    // The conjugate gradient of the last substep.
    const BlockSystem::Result& lastSolve() const { return last_; }
    // Numeric factorisations of the spring graph preconditioner so far.
    long factorisations() const { return graph_.factorisations(); }

private:
    double tolerance_ = 1e-4;
    int maxIterations_ = 200;
    double dampingRate_ = 0;
    Method method_ = Method::BackwardEuler;
    Preconditioner preconditioner_ = Preconditioner::SpringGraph;

    ForceJacobian jacobian_;
    BlockSystem system_;
    SpringGraphPreconditioner graph_;
    std::vector<Vec3d> rhs_, dv_, history_;
    // BDF2's state one substep back (the start of the last substep), and that substep's h.
    std::vector<Vec3> previousX_, previousV_;
    double previousH_ = 0;
    bool havePrevious_ = false;
    BlockSystem::Result last_;
};

}  // namespace weft::implicit_euler
