#include "SemiImplicitEuler.h"

#include <weft/Cloth.h>

#include <cmath>

namespace weft {

SemiImplicitEuler::SemiImplicitEuler() : Integrator(0.00025, 0.1) {
    params().real("viscosity", viscosity_, 0.9998).range(0.0, 1.0).group("Damping")
        .help("The seed's factor multiplying every velocity once per substep (1 keeps all of "
              "it); ignored when damping_rate is positive.");
    params().real("damping_rate", dampingRate_, 0.0).range(0.0, 1e6).unit("1/s").group("Damping")
        .help("When positive, velocities decay as exp(-damping_rate t) whatever the time step, "
              "replacing viscosity.");
}

void SemiImplicitEuler::step(const StepContext& context, Cloth& cloth) {
    context.computeForces(cloth);
    const Real dt = context.dt;
    // The rate form computed in double: exp(-r dt) is within float epsilon of 1 for small
    // steps, and its difference from 1 is what damps.
    const Real factor = dampingRate_ > 0
                            ? static_cast<Real>(std::exp(-dampingRate_ * double(context.dt)))
                            : static_cast<Real>(viscosity_);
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
        v[p] = (v[p] + dt * (w * force[p] + g)) * factor;
        x[p] += dt * v[p];
    }
}

}  // namespace weft
