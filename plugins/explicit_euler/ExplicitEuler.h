#pragma once
// The seed's first integrator, forward Euler: both updates use the state at t,
//     x(t+dt) = x(t) + dt v(t),   v(t+dt) = (v(t) + dt a(t)) viscosity,
// with a = force / m + acceleration for free particles. It gains energy on every
// oscillation (a factor 1 + (w dt)^2 per step for a spring), so it is kept for
// comparison and teaching; semi_implicit_euler is the one to use.

#include <weft/Integrator.h>

namespace weft::explicit_euler {

class ExplicitEuler : public Integrator {
public:
    ExplicitEuler();

    void step(const StepContext& context, Cloth& cloth) override;

private:
    double viscosity_ = 1;
};

}  // namespace weft::explicit_euler
