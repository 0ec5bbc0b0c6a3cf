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
    context.computeForces(cloth);
    const Real viscosity = static_cast<Real>(viscosity_);
    const Vec3 gravity = cloth.acceleration;
    const Real* invMassData = cloth.invMass.data();
    const Vec3* forceData = cloth.force.data();
    Vec3* xData = cloth.x.data();
    Vec3* vData = cloth.v.data();
    // Each particle on its own: split between threads, the result is the same for any count.
    parallelFor(
        context.threads, cloth.particleCount(),
        [&](std::size_t begin, std::size_t end) {
            // Local copies: the compiler keeps them in registers, where it would reload the
            // closure's members after every store to x or v.
            const Real dt = context.dt;
            const Real nu = viscosity;
            const Vec3 g = gravity;
            const Real* invMass = invMassData;
            const Vec3* force = forceData;
            Vec3* x = xData;
            Vec3* v = vData;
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
        },
        kParticleLoopGrain);
}

}  // namespace weft::explicit_euler
