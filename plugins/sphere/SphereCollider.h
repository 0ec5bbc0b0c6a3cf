#pragma once
// A solid sphere. The default `contact` response holds particles `thickness` outside it,
// with restitution and Coulomb friction, and follows its motion (SurfaceCollider.h): a ball
// that turns about its centre (`pivot` at the centre, `angular_velocity`) turns the cloth
// lying on it. The report's rule, `response: stop`: a particle closer to the centre than the
// radius is stopped (velocity and force 0) and put back on the surface along the
// centre-to-particle direction.
//
// In its own frame the sphere is centred at the origin; its placement moves it to `center`.

#include <weft/SurfaceCollider.h>

namespace weft::sphere {

class SphereCollider final : public SurfaceCollider {
public:
    SphereCollider();

protected:
    // The radius must be positive.
    void checkShape() const override;
    Eigen::Isometry3d placement() const override;
    std::optional<SurfacePoint> nearest(const Vec3& p, Real within) const override;
    std::optional<SurfacePoint> firstCrossing(const Vec3& from, const Vec3& to) const override;
    RenderMesh localRenderMesh() const override;

private:
    Vec3d center_;
    double radius_ = 1;
};

}  // namespace weft::sphere
