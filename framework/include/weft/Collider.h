#pragma once
// A collider keeps particles out of a solid, after each substep. A collider that the editor
// should draw also takes the Drawable role (Drawable.h).

#include <weft/Component.h>
#include <weft/StepContext.h>

namespace weft {

class Collider : public Component {
public:
    ~Collider() override;
    ComponentKind kind() const final { return ComponentKind::Collider; }

    virtual void resolve(const StepContext& context, Cloth& cloth) = 0;

    // Distance from the solid's surface, negative inside it.
    virtual Real signedDistance(const Vec3& p) const = 0;
};

}  // namespace weft
