#include "Gravity.h"

#include <weft/Cloth.h>

namespace weft::gravity {

Gravity::Gravity() {
    params()
        .vec3("g", g_, Vec3d(0, -9.81, 0))
        .unit("m/s²")
        .group("Gravity")
        .help("Gravitational acceleration added to every free particle's acceleration.");
}

void Gravity::addForces(const StepContext&, Cloth& cloth) { cloth.acceleration += g_.cast<Real>(); }

std::optional<double> Gravity::potentialEnergy(const Cloth& cloth) const {
    double energy = 0;
    for (std::size_t p = 0; p < cloth.particleCount(); ++p)
        if (cloth.invMass[p] > 0)
            energy -= double(cloth.mass[p]) * g_.dot(cloth.x[p].cast<double>());
    return energy;
}

}  // namespace weft::gravity
