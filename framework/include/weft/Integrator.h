#pragma once
// An integrator advances positions and velocities by one substep. Every integrator has a
// time step `dt` and a number of `substeps` (each of dt / substeps); the Simulation reads
// both and runs constraints and colliders after each substep.

#include <weft/Component.h>
#include <weft/StepContext.h>

namespace weft {

class Integrator : public Component {
public:
    ~Integrator() override;
    ComponentKind kind() const final { return ComponentKind::Integrator; }

    double timeStep() const { return dt_; }
    int substeps() const { return substeps_; }

    // Advances the cloth by context.dt, evaluating forces through context.computeForces.
    virtual void step(const StepContext& context, Cloth& cloth) = 0;

    // True when step() itself runs the constraints' project() and the colliders (position
    // based solvers do so inside their iterations); the Simulation then skips them.
    virtual bool resolvesConstraints() const { return false; }

protected:
    // Declares `dt` (default defaultDt, at most maxDt) and `substeps` (default
    // defaultSubsteps) in group "Time".
    Integrator(double defaultDt, double maxDt, int defaultSubsteps = 1);

private:
    double dt_ = 0;
    int substeps_ = 1;
};

}  // namespace weft
