#pragma once
// The tutorial's collider (docs/writing-plugins.md): an axis-aligned box, solid inside.
//
// A particle that ends a substep inside the box (or closer to it than `thickness`) is put
// back on the surface where it is nearest: through the face it penetrates least when it is
// inside, along the direction from the nearest surface point when it is within the thickness
// outside (round edges and corners). Then the response that every collider shares
// (ContactResponse.h): `stop` stops it, as the report's sphere does; `contact` removes the
// approaching normal velocity, or reflects it by the restitution, and applies Coulomb
// friction along the surface.
//
// A particle that moves more than half the box's smallest size in one substep can come out
// on the far side: keep boxes thicker than a substep's travel.
//
// Besides its kind it takes one role, Drawable: the editor draws it from its render mesh.

#include <weft/Collider.h>
#include <weft/ContactResponse.h>
#include <weft/Drawable.h>

namespace tutorial {

class BoxCollider final : public weft::Collider, public weft::Drawable {
public:
    BoxCollider();

    // Refuses a half extent that is not positive (a ParameterError naming NAME.half_extents).
    void attach(weft::Cloth& cloth) override;
    void resolve(const weft::StepContext& context, weft::Cloth& cloth) override;
    // Exact distance to the box surface, negative inside.
    weft::Real signedDistance(const weft::Vec3& p) const override;
    // Drawable: the shape changes only with the parameters (the `move` action sets center).
    std::uint64_t renderRevision() const override { return params().revision(); }
    weft::RenderMesh renderMesh() const override;

private:
    void checkHalfExtents() const;

    weft::Vec3d center_;
    weft::Vec3d halfExtents_;
    weft::ContactResponse response_;
};

}  // namespace tutorial
