#include "PlaneCollider.h"

namespace weft::plane {

PlaneCollider::PlaneCollider()
    : SurfaceCollider("stop particles at or below the plane where they are") {
    params()
        .vec3("point", point_, Vec3d(0, -10, 0))
        .unit("m")
        .group("Plane")
        .help("A point on the plane (the report's ground is y = -10).");
    params()
        .vec3("normal", normal_, Vec3d(0, 1, 0))
        .group("Plane")
        .help("Direction pointing out of the solid side; normalised, must not be zero.");
}

Vec3d PlaneCollider::unitNormal() const {
    const double length = normal_.norm();
    if (!(length > 0)) {
        throw ParameterError(name(), "normal",
                             "[0, 0, 0] has no direction; expected a non-zero "
                             "vector pointing out of the solid side");
    }
    return normal_ / length;
}

Eigen::Isometry3d PlaneCollider::placement() const {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translate(point_);
    const double length = normal_.norm();
    // A zero normal has no placement; attach() refuses it, and until then the plane is level.
    if (length > 0)
        pose.rotate(Eigen::Quaterniond::FromTwoVectors(Vec3d::UnitY(), normal_ / length));
    return pose;
}

std::optional<SurfacePoint> PlaneCollider::nearest(const Vec3& p, Real within) const {
    if (!(p.y() < within)) return std::nullopt;
    return SurfacePoint{Vec3(p.x(), 0, p.z()), Vec3::UnitY(), p.y()};
}

std::optional<SurfacePoint> PlaneCollider::firstCrossing(const Vec3& from, const Vec3& to) const {
    if (!(from.y() >= 0 && to.y() < 0)) return std::nullopt;
    const Real s = from.y() / (from.y() - to.y());
    const Vec3 at = from + s * (to - from);
    return SurfacePoint{Vec3(at.x(), 0, at.z()), Vec3::UnitY(), 0};
}

std::optional<Vec3> PlaneCollider::stopAt(const Vec3& p) const {
    if (p.y() <= 0) return p;
    return std::nullopt;
}

RenderMesh PlaneCollider::localRenderMesh() const {
    checkShape();
    constexpr Real kHalfSize = 1000;  // m
    return planeRenderMesh(Vec3::Zero(), Vec3::UnitY(), kHalfSize);
}

}  // namespace weft::plane
