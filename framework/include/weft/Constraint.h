#pragma once
// A constraint corrects the cloth after integration (pins, stretch limits) and may change
// its topology once a step is complete (tearing).

#include <weft/Component.h>
#include <weft/StepContext.h>

namespace weft {

class Constraint : public Component {
public:
    ~Constraint() override;
    ComponentKind kind() const final { return ComponentKind::Constraint; }

    // After each substep's integration, before the colliders.
    virtual void project(const StepContext& context, Cloth& cloth);
    // Once after all substeps of a step.
    virtual void postStep(const StepContext& context, Cloth& cloth);
};

}  // namespace weft
