#pragma once
// An infinite plane, solid on the side opposite its normal. The report's ground is the plane
// y = -10 with `response: stop`: a particle on or below it gets velocity 0 and keeps its
// position. The default `contact` response holds particles `thickness` above it, with
// restitution and Coulomb friction, and follows its motion (SurfaceCollider.h).
//
// In its own frame the plane is y = 0 with the solid below; its placement puts the origin at
// `point` and turns +y onto `normal`.

#include <weft/SurfaceCollider.h>

namespace weft::plane {

class PlaneCollider final : public SurfaceCollider {
public:
    PlaneCollider();

    // The normalised normal; throws ParameterError for a zero normal.
    Vec3d unitNormal() const;

protected:
    void checkShape() const override { (void)unitNormal(); }
    Eigen::Isometry3d placement() const override;
    std::optional<SurfacePoint> nearest(const Vec3& p, Real within) const override;
    std::optional<SurfacePoint> firstCrossing(const Vec3& from, const Vec3& to) const override;
    // The report's ground: a particle on or below it stays where it is (and gets the
    // plane's velocity, 0 for the report's ground at rest).
    std::optional<Vec3> stopAt(const Vec3& p) const override;
    // A square of 2 km around `point`, drawn as ground: far wider than any view of a cloth,
    // whose grid fades out long before its edge.
    RenderMesh localRenderMesh() const override;

private:
    Vec3d point_;
    Vec3d normal_;
};

}  // namespace weft::plane
