#pragma once
// The seed's integrator, semi-implicit (symplectic) Euler with the scene's viscosity:
//     v(t+dt) = (v(t) + dt a(t)) factor,   x(t+dt) = x(t) + dt v(t+dt),
// a = force / m + acceleration for free particles. The factor is `viscosity`, applied once
// per substep as the seed does, so its damping per second depends on dt; when
// `damping_rate` r is positive the factor is exp(-r dt) instead, which damps velocities by
// e^(-r t) whatever the step.

#include <weft/Integrator.h>

namespace weft::semi_implicit_euler {

class SemiImplicitEuler : public Integrator {
public:
    SemiImplicitEuler();

    void step(const StepContext& context, Cloth& cloth) override;

private:
    double viscosity_ = 0.9998;
    double dampingRate_ = 0;
};

}  // namespace weft::semi_implicit_euler
