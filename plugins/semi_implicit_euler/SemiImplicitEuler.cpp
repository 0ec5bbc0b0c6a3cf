#include "SemiImplicitEuler.h"

#include <weft/Cloth.h>
#include <weft/Parallel.h>

#include <cmath>

namespace weft::semi_implicit_euler {

SemiImplicitEuler::SemiImplicitEuler() : Integrator(0.00025, 0.1) {
    params()
        .real("viscosity", viscosity_, 0.9998)
        .range(0.0, 1.0)
        .group("Damping")
        .help("The seed's factor multiplying every velocity once per substep (1 keeps all of "
              "it); ignored when damping_rate is positive.");
    params()
        .real("damping_rate", dampingRate_, 0.0)
        .range(0.0, 1e6)
        .unit("1/s")
        .group("Damping")
        .help("When positive, velocities decay as exp(-damping_rate t) whatever the time step, "
              "replacing viscosity.");
}

void SemiImplicitEuler::step(const StepContext& context, Cloth& cloth) {
    // The rate form computed in double: exp(-r dt) is within float epsilon of 1 for small
    // steps, and its difference from 1 is what damps.
    const Real factor = dampingRate_ > 0
                            ? static_cast<Real>(std::exp(-dampingRate_ * double(context.dt)))
                            : static_cast<Real>(viscosity_);
    // Each particle on its own: split between threads, the result is the same for any count.
    // The forces on them too: one parallel job when every force computes by parts.
    context.integrateParticles(cloth, [&](std::size_t begin, std::size_t end) {
        // Local copies: the compiler keeps them in registers, where it would reload the
        // closure's members after every store to x or v.
        const Real dt = context.dt;
        const Real f = factor;
        const Vec3 g = cloth.acceleration;  // the forces' uniform part, computed by now
        const Real* invMass = cloth.invMass.data();
        const Vec3* force = cloth.force.data();
        Vec3* x = cloth.x.data();
        Vec3* v = cloth.v.data();
        for (std::size_t p = begin; p < end; ++p) {
            const Real w = invMass[p];
            // A pinned particle has no motion of its own: it stays where it is, at rest.
            if (w == Real(0)) {
                v[p].setZero();
                continue;
            }
            const Vec3 velocity = (v[p] + dt * (w * force[p] + g)) * f;
            v[p] = velocity;
            x[p] += dt * velocity;
        }
    });
}

}  // namespace weft::semi_implicit_euler
