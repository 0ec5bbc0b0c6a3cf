#pragma once
// The seed's spring force: Hooke along each spring plus damping of the relative velocity
// projected on it. For spring (i, j) with d = (xj - xi) / |xj - xi|,
//     f = (k (|xj - xi| - L0) + c ((vj - vi) . d)) d   on i,   -f on j,
// with k, c and L0 taken per spring from the cloth and scaled by the two parameters.

#include <weft/Force.h>

namespace weft {

class SpringForce : public Force {
public:
    SpringForce();

    void addForces(const StepContext& context, Cloth& cloth) override;
    // Sum of 1/2 k (l - L0)^2 with the scaled stiffness, J.
    std::optional<double> potentialEnergy(const Cloth& cloth) const override;

private:
    double stiffnessScale_ = 1;
    double dampingScale_ = 1;
};

}  // namespace weft
