#include "ExplicitEuler.h"

#include <weft/Cloth.h>

namespace weft {

ExplicitEuler::ExplicitEuler() : Integrator(0.00025, 0.1) {
    params().real("viscosity", viscosity_, 1.0).range(0.0, 1.0).group("Damping")
        .help("Factor multiplying every velocity once per step (1 keeps all of it).");
}

void ExplicitEuler::step(const StepContext& context, Cloth& cloth) {
    context.computeForces(cloth);
    const Real dt = context.dt;
    const Real nu = static_cast<Real>(viscosity_);
    const Vec3 g = cloth.acceleration;
    const std::vector<Real>& invMass = cloth.invMass;
    const std::vector<Vec3>& force = cloth.force;
    std::vector<Vec3>& x = cloth.x;
    std::vector<Vec3>& v = cloth.v;
    const std::size_t n = cloth.particleCount();
    for (std::size_t p = 0; p < n; ++p) {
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
}

}  // namespace weft
