#pragma once
// An infinite plane, solid on the side opposite its normal. The seed's ground is the
// plane y = -10 with the `stop` response: a particle on or below it gets velocity 0 and
// keeps its position. The `contact` response projects particles back to the surface and
// applies restitution and Coulomb friction.

#include <weft/Cloth.h>
#include <weft/Collider.h>
#include <weft/ContactResponse.h>
#include <weft/Drawable.h>

namespace weft::plane {

class PlaneCollider final : public Collider, public Drawable {
public:
    PlaneCollider();

    // Checks the normal (it must not be zero).
    void attach(Cloth& cloth) override;
    void resolve(const StepContext& context, Cloth& cloth) override;
    // n · (p - point), with n the normalised normal.
    Real signedDistance(const Vec3& p) const override;
    std::uint64_t renderRevision() const override { return params().revision(); }
    // A square of 2 km around `point`, drawn as ground: far wider than any view of a cloth,
    // whose grid fades out long before its edge.
    RenderMesh renderMesh() const override;

    // The normalised normal; throws ParameterError for a zero normal.
    Vec3d unitNormal() const;

private:
    Vec3d point_;
    Vec3d normal_;
    ContactResponse response_;
};

}  // namespace weft::plane
