#pragma once
// A force: accumulates into cloth.force (newtons per particle) or into cloth.acceleration
// (a uniform acceleration, as the seed applies gravity). Loops over the cloth's arrays.

#include <weft/Component.h>
#include <weft/StepContext.h>

#include <optional>

namespace weft {

struct ForceJacobian;

class Force : public Component {
public:
    ~Force() override;
    ComponentKind kind() const final { return ComponentKind::Force; }

    virtual void addForces(const StepContext& context, Cloth& cloth) = 0;

    // Potential energy stored by a conservative force (J), for statistics and tests;
    // nullopt for forces that have none (damping, wind).
    virtual std::optional<double> potentialEnergy(const Cloth& cloth) const;

    // For implicit integrators: adds this force's derivatives df/dx and df/dv at the cloth's
    // current state to `jacobian` (see ForceJacobian.h) and returns true. The default adds
    // nothing and returns false: the force is then taken as constant over a step.
    virtual bool addJacobians(const StepContext& context, const Cloth& cloth,
                              ForceJacobian& jacobian) const;
};

}  // namespace weft
