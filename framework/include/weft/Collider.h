#pragma once
// A collider keeps particles out of a solid, after each substep.

#include <weft/Component.h>
#include <weft/StepContext.h>

namespace weft {

// What the editor draws for a collider (it never sees plugin headers).
struct ColliderShape {
    enum class Kind { None, Plane, Sphere, Box } kind = Kind::None;
    Vec3 center = Vec3::Zero();   // plane: a point on it; sphere, box: centre
    Vec3 normal = Vec3::UnitY();  // plane
    Vec3 halfExtents = Vec3::Zero();  // box
    Real radius = 0;              // sphere
};

class Collider : public Component {
public:
    ~Collider() override;
    ComponentKind kind() const final { return ComponentKind::Collider; }

    virtual void resolve(const StepContext& context, Cloth& cloth) = 0;

    // Distance from the solid's surface, negative inside it.
    virtual Real signedDistance(const Vec3& p) const = 0;

    virtual ColliderShape shape() const { return {}; }
};

}  // namespace weft
