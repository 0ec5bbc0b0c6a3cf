#pragma once
// A force: accumulates into cloth.force (newtons per particle) or into cloth.acceleration
// (a uniform acceleration, as the seed applies gravity). Loops over the cloth's arrays.

#include <weft/Component.h>
#include <weft/StepContext.h>

#include <optional>

namespace weft {

class Force : public Component {
public:
    ~Force() override;
    ComponentKind kind() const final { return ComponentKind::Force; }

    virtual void addForces(const StepContext& context, Cloth& cloth) = 0;

    // Potential energy stored by a conservative force (J), for statistics and tests;
    // nullopt for forces that have none (damping, wind).
    virtual std::optional<double> potentialEnergy(const Cloth& cloth) const;
};

}  // namespace weft
