#pragma once
// An integrator advances positions and velocities by one substep. Every integrator has a
// time step `dt` and a number of `substeps` (each of dt / substeps); the Simulation reads
// both and, after each substep, runs the constraints and colliders that the integrator did
// not run itself (StepContext::projectConstraints, resolveCollisions).

#include <weft/Component.h>
#include <weft/StepContext.h>

namespace weft {

class Integrator : public Component {
public:
    ~Integrator() override;
    ComponentKind kind() const final { return ComponentKind::Integrator; }

    double timeStep() const { return dt_; }
    int substeps() const { return substeps_; }

    // Advances the cloth by context.dt, evaluating forces through context.computeForces. A
    // position based solver runs context.projectConstraints and context.resolveCollisions
    // inside its iterations; any other leaves them to the Simulation.
    virtual void step(const StepContext& context, Cloth& cloth) = 0;

protected:
    // Declares `dt` (default defaultDt, at most maxDt) and `substeps` (default
    // defaultSubsteps) in group "Time".
    Integrator(double defaultDt, double maxDt, int defaultSubsteps = 1);

private:
    double dt_ = 0;
    int substeps_ = 1;
};

}  // namespace weft
