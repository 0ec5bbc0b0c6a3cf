#include "TriangleAirForce.h"

#include <algorithm>
#include <cmath>

namespace weft::aerodynamics {

namespace {

struct Incidence {
    double area = 0;    // m^2
    Vec3d normal;       // unit
    double speed = 0;   // |v_rel|, m/s
    Vec3d along;        // v_rel / |v_rel|
    double cosine = 0;  // n . along
    bool valid() const { return area > 0 && speed > 0; }
};

Incidence incidence(const Vec3d& areaNormal, const Vec3d& relativeVelocity) {
    Incidence in;
    const double twiceArea = areaNormal.norm();
    in.speed = relativeVelocity.norm();
    if (!(twiceArea > 0) || !(in.speed > 0)) return Incidence{};
    in.area = 0.5 * twiceArea;
    in.normal = areaNormal / twiceArea;
    in.along = relativeVelocity / in.speed;
    in.cosine = std::clamp(in.normal.dot(in.along), -1.0, 1.0);
    return in;
}

}  // namespace

Vec3d triangleAirForce(const Vec3d& areaNormal, const Vec3d& relativeVelocity,
                       const AirCoefficients& air) {
    const Incidence in = incidence(areaNormal, relativeVelocity);
    if (!in.valid()) return Vec3d::Zero();
    const double pressure = in.area * in.speed * in.speed;  // A |v_rel|^2
    Vec3d force = (-air.halfRhoDrag * pressure * std::abs(in.cosine)) * in.along;
    if (air.halfRhoLift != 0) {
        // sin theta l = (n . v) v - n
        const Vec3d sinTimesLift = in.cosine * in.along - in.normal;
        force += (air.halfRhoLift * pressure * in.cosine) * sinTimesLift;
    }
    return force;
}

Mat3 triangleDragJacobian(const Vec3d& areaNormal, const Vec3d& relativeVelocity,
                          const AirCoefficients& air) {
    const Incidence in = incidence(areaNormal, relativeVelocity);
    if (!in.valid()) return Mat3::Zero();
    const double size = air.halfRhoDrag * in.area * std::abs(in.cosine) * in.speed;
    const Eigen::Matrix3d jacobian =
        -size * (Eigen::Matrix3d::Identity() + in.along * in.along.transpose());
    return jacobian.cast<Real>();
}

}  // namespace weft::aerodynamics
