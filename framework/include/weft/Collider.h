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

    // True for a collider that keeps the cloth apart from itself (self_collision) rather
    // than out of a solid. Such colliders run after all the others in every substep,
    // whatever the scene's order, so that the solids have placed the cloth before they
    // check it, and what they leave stands at the end of the substep.
    virtual bool keepsClothApartFromItself() const { return false; }
};

}  // namespace weft
