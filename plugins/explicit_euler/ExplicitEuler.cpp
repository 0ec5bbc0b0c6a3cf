#include "ExplicitEuler.h"

#include <weft/Cloth.h>
#include <weft/Parallel.h>

namespace weft::explicit_euler {

ExplicitEuler::ExplicitEuler() : Integrator(0.00025, 0.1) {
    params()
        .real("viscosity", viscosity_, 1.0)
        .range(0.0, 1.0)
        .group("Damping")
        .help("Factor multiplying every velocity once per step (1 keeps all of it).");
}

void ExplicitEuler::step(const StepContext& context, Cloth& cloth) {
    const Real viscosity = static_cast<Real>(viscosity_);
    // Each particle on its own: split between threads, the result is the same for any count.
    // The forces on them too: one parallel job when every force computes by parts.
    context.integrateParticles(cloth, [&](std::size_t begin, std::size_t end) {
        // Local copies: the compiler keeps them in registers, where it would reload the
        // closure's members after every store to x or v.
        const Real dt = context.dt;
        const Real nu = viscosity;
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
            const Vec3 a = w * force[p] + g;
            x[p] += dt * v[p];
            v[p] = (v[p] + dt * a) * nu;
        }
    });
}

}  // namespace weft::explicit_euler
