#include "AirDrag.h"

#include <weft/Cloth.h>
#include <weft/ForceJacobian.h>

namespace weft::air_drag {

AirDrag::AirDrag() {
    params()
        .real("coefficient", coefficient_, 0.01)
        .range(0.0, 1e6)
        .unit("N·s/m")
        .group("Drag")
        .help("Drag force per unit of velocity on each free particle, f = -coefficient v.");
}

void AirDrag::addForces(const StepContext&, Cloth& cloth) {
    const Real c = static_cast<Real>(coefficient_);
    const std::vector<Real>& invMass = cloth.invMass;
    const std::vector<Vec3>& v = cloth.v;
    std::vector<Vec3>& force = cloth.force;
    const std::size_t n = cloth.particleCount();
    for (std::size_t p = 0; p < n; ++p)
        if (invMass[p] > Real(0)) force[p] -= c * v[p];
}

bool AirDrag::addJacobians(const StepContext&, const Cloth& cloth, ForceJacobian& jacobian) const {
    const Mat3 derivative = -static_cast<Real>(coefficient_) * Mat3::Identity();
    for (std::size_t p = 0; p < cloth.particleCount(); ++p)
        if (cloth.invMass[p] > Real(0))
            jacobian.blocks.push_back({Index(p), Mat3::Zero(), derivative});
    return true;
}

}  // namespace weft::air_drag
