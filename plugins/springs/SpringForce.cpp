#include "SpringForce.h"

#include <weft/Cloth.h>

namespace weft {

SpringForce::SpringForce() {
    params().real("stiffness_scale", stiffnessScale_, 1.0).range(0.0, 1e6).group("Springs")
        .help("Factor applied to every spring's own stiffness k.");
    params().real("damping_scale", dampingScale_, 1.0).range(0.0, 1e6).group("Springs")
        .help("Factor applied to every spring's own damping c.");
}

void SpringForce::addForces(const StepContext&, Cloth& cloth) {
    const SpringArrays& s = cloth.springs;
    const Real kScale = static_cast<Real>(stiffnessScale_);
    const Real cScale = static_cast<Real>(dampingScale_);
    const std::vector<Vec3>& x = cloth.x;
    const std::vector<Vec3>& v = cloth.v;
    std::vector<Vec3>& force = cloth.force;
    const std::size_t count = s.size();
    for (std::size_t e = 0; e < count; ++e) {
        const Index a = s.i[e];
        const Index b = s.j[e];
        const Vec3 delta = x[b] - x[a];
        const Real length = delta.norm();
        // Coincident ends give no direction to push along; the spring waits until they part.
        if (!(length > Real(0))) continue;
        const Vec3 d = delta / length;
        const Real magnitude = kScale * s.stiffness[e] * (length - s.restLength[e]) +
                               cScale * s.damping[e] * (v[b] - v[a]).dot(d);
        const Vec3 f = magnitude * d;
        force[a] += f;
        force[b] -= f;
    }
}

std::optional<double> SpringForce::potentialEnergy(const Cloth& cloth) const {
    const SpringArrays& s = cloth.springs;
    // Summed in double: cloths have many springs, each with a tiny energy.
    double energy = 0;
    for (std::size_t e = 0; e < s.size(); ++e) {
        const double length = (cloth.x[s.j[e]] - cloth.x[s.i[e]]).cast<double>().norm();
        const double stretch = length - double(s.restLength[e]);
        energy += 0.5 * stiffnessScale_ * double(s.stiffness[e]) * stretch * stretch;
    }
    return energy;
}

}  // namespace weft
