#pragma once
// Linear drag on each free particle's absolute velocity, f = -coefficient v: still air.
// Unlike the seed's viscosity factor its effect does not depend on the time step, and a
// falling particle reaches the terminal velocity m g / coefficient.

#include <weft/Force.h>

namespace weft::air_drag {

class AirDrag : public Force {
public:
    AirDrag();

    void addForces(const StepContext& context, Cloth& cloth) override;
    // df_p/dv_p = -coefficient I on each free particle.
    bool addJacobians(const StepContext& context, const Cloth& cloth,
                      ForceJacobian& jacobian) const override;

private:
    double coefficient_ = 0.01;
};

}  // namespace weft::air_drag
