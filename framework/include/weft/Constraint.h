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
    // Whether project() would change anything now. False (pins that are not being moved)
    // lets the substep leave the call out, and with it the check of the state that a
    // change of it would need afterwards. The default, true, always calls it.
    virtual bool projectsAnything() const;
    // Once after all substeps of a step.
    virtual void postStep(const StepContext& context, Cloth& cloth);
};

}  // namespace weft
