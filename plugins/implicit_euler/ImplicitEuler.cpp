#include "ImplicitEuler.h"

#include <weft/Cloth.h>
#include <weft/Force.h>
#include <weft/Parallel.h>
#include <weft/Roles.h>
#include <weft/SpringJacobians.h>
#include <weft/SpringSource.h>

#include <cmath>

namespace weft::implicit_euler {

ImplicitEuler::ImplicitEuler() : Integrator(1.0 / 60.0, 0.1) {
    params()
        .real("tolerance", tolerance_, 1e-4)
        .range(1e-12, 1.0)
        .group("Solver")
        .help("The conjugate gradient stops once the residual is this fraction of the right-hand "
              "side.");
    params()
        .integer("max_iterations", maxIterations_, 200)
        .range(1, 100000)
        .group("Solver")
        .help("Most conjugate gradient iterations per substep; a solve that stops there uses "
              "the velocity change it has.");
    params()
        .real("damping_rate", dampingRate_, 0.0)
        .range(0.0, 1e6)
        .unit("1/s")
        .group("Damping")
        .help("Velocities decay as exp(-damping_rate t) besides the method's own damping.");
}

void ImplicitEuler::step(const StepContext& context, Cloth& cloth) {
    context.computeForces(cloth);
    jacobian_.clear();
    jacobian_.definite = true;  // conjugate gradients need a definite system
    for (Force* force : context.forces) {
        if (force->addJacobians(context, cloth, jacobian_)) continue;
        // A spring source without derivatives of its own still gets the implicit treatment
        // its stiff springs need: the report's spring derivatives with its scales.
        if (const SpringSource* springs = roleOf<SpringSource>(*force))
            addSpringJacobians(cloth, springs->stiffnessScale(), springs->dampingScale(),
                               context.threads, jacobian_);
    }

    const double h = double(context.dt);
    const std::size_t n = cloth.particleCount();
    system_.assemble(jacobian_, cloth.mass, cloth.invMass, h, context.threads);

    // b = h (f + h K v), f = force + m a on free particles.
    const Vec3d a = cloth.acceleration.cast<double>();
    rhs_.resize(n);
    parallelFor(
        context.threads, n,
        [&](std::size_t begin, std::size_t end) {
            for (std::size_t p = begin; p < end; ++p)
                rhs_[p] = h * (cloth.force[p].cast<double>() + double(cloth.mass[p]) * a);
        },
        2048);
    system_.addStiffnessTimes(cloth.v, rhs_, h * h, context.threads);
    last_ = system_.solve(rhs_, dv_, tolerance_, maxIterations_, context.threads);

    // In double: exp(-r h) differs from 1 by less than float epsilon for small steps.
    const Real keep = static_cast<Real>(std::exp(-dampingRate_ * h));
    const Real hr = context.dt;
    parallelFor(
        context.threads, n,
        [&](std::size_t begin, std::size_t end) {
            for (std::size_t p = begin; p < end; ++p) {
                // A pinned particle has no motion of its own: pins move it in project().
                if (cloth.invMass[p] == Real(0)) {
                    cloth.v[p].setZero();
                    continue;
                }
                cloth.v[p] = (cloth.v[p] + dv_[p].cast<Real>()) * keep;
                cloth.x[p] += hr * cloth.v[p];
            }
        },
        2048);
}

}  // namespace weft::implicit_euler
