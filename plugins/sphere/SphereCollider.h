#pragma once
// A solid sphere. The seed's response: a particle closer to the centre than the radius is
// stopped (velocity and force 0) and put back on the surface along the centre-to-particle
// direction. The `contact` response puts it back the same way and applies restitution and
// Coulomb friction.

#include <weft/Cloth.h>
#include <weft/Collider.h>
#include <weft/ContactResponse.h>
#include <weft/Drawable.h>

namespace weft::sphere {

class SphereCollider final : public Collider, public Drawable {
public:
    SphereCollider();

    // Checks the radius (it must be positive).
    void attach(Cloth& cloth) override;
    void resolve(const StepContext& context, Cloth& cloth) override;
    // |p - center| - radius.
    Real signedDistance(const Vec3& p) const override;
    std::uint64_t renderRevision() const override { return params().revision(); }
    RenderMesh renderMesh() const override;

private:
    Vec3d center_;
    double radius_ = 1;
    ContactResponse response_;
};

}  // namespace weft::sphere
