#include "BoxCollider.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace tutorial {

using weft::Real;
using weft::SurfacePoint;
using weft::Vec3;
using weft::Vec3d;

BoxCollider::BoxCollider()
    // The base declares response, mu, restitution, thickness, velocity, angular_velocity and
    // pivot; this says what the report's rule does here.
    : SurfaceCollider("stop particles inside and put them on the nearest face") {
    params()
        .vec3("center", center_, Vec3d(0, -1, 0))
        .unit("m")
        .group("Box")
        .help("Centre of the box (at time 0, when it moves).");
    params()
        .vec3("half_extents", halfExtents_, Vec3d(0.5, 0.5, 0.5))
        .unit("m")
        .group("Box")
        .help("Half its size along x, y and z; each must be positive.");

    weft::ParamSpec offset;
    offset.name = "offset";
    offset.type = weft::ParamType::Vec3;
    offset.defaultValue = Vec3d(0, 0, 0);
    offset.unit = "m";
    offset.help = "Displacement of the box.";
    // A jump, not a motion: attach() starts the pose over, so that the next substep does not
    // sweep the box from its old place to the new one through the cloth (as it does for a
    // centre that a track animates), flinging what lies in its way at offset / dt.
    addAction(weft::Action{"move",
                           "Moves the box by an offset at once (the cloth stays where it is).",
                           {offset},
                           [this](weft::ActionContext& context, const weft::ActionArgs& args) {
                               params().set("center", center_ + std::get<Vec3d>(args.at("offset")));
                               attach(context.cloth);
                           }});
}

void BoxCollider::checkShape() const {
    if (!(halfExtents_.minCoeff() > 0)) {
        throw weft::ParameterError(
            name(), "half_extents",
            "[" + std::to_string(halfExtents_.x()) + ", " + std::to_string(halfExtents_.y()) +
                ", " + std::to_string(halfExtents_.z()) +
                "] is not a box; expected three half sizes greater than 0 m");
    }
}

Eigen::Isometry3d BoxCollider::placement() const {
    return Eigen::Isometry3d(Eigen::Translation3d(center_));
}

std::optional<SurfacePoint> BoxCollider::nearest(const Vec3& p, Real within) const {
    const Vec3 h = halfExtents_.cast<Real>();
    // d > 0 along an axis where p is beyond the slab of that axis.
    const Vec3 d = p.cwiseAbs() - h;
    SurfacePoint surface;
    if (d.maxCoeff() <= Real(0)) {
        // Inside (or on a face): out through the face it is nearest to, the largest d.
        int axis = 0;
        surface.distance = d.maxCoeff(&axis);
        surface.normal = Vec3::Zero();
        surface.normal[axis] = p[axis] < Real(0) ? Real(-1) : Real(1);
        surface.point = p;
        surface.point[axis] = surface.normal[axis] * h[axis];
    } else {
        // Outside: from the nearest point of the surface, p clamped to the box.
        surface.point = p.cwiseMax(-h).cwiseMin(h);
        const Vec3 away = p - surface.point;
        surface.distance = away.norm();
        surface.normal = away / surface.distance;
    }
    if (!(surface.distance < within)) return std::nullopt;
    return surface;
}

std::optional<SurfacePoint> BoxCollider::firstCrossing(const Vec3& from, const Vec3& to) const {
    const Vec3d h = halfExtents_;
    const Vec3d f = from.cast<double>();
    if ((f.cwiseAbs() - h).maxCoeff() < 0) return std::nullopt;  // starts inside
    const Vec3d d = (to - from).cast<double>();
    // The path is inside the slab |x_a| <= h_a for s in [in_a, out_a]; inside the box for
    // s in [enter, leave], entering through the face of the axis whose slab it enters last.
    double enter = -std::numeric_limits<double>::infinity();
    double leave = std::numeric_limits<double>::infinity();
    int axis = -1;
    for (int a = 0; a < 3; ++a) {
        if (d[a] == 0) {
            if (std::abs(f[a]) > h[a]) return std::nullopt;  // beside the slab all the way
            continue;
        }
        const double s1 = (-h[a] - f[a]) / d[a];
        const double s2 = (h[a] - f[a]) / d[a];
        const double in = std::min(s1, s2), out = std::max(s1, s2);
        if (in > enter) {
            enter = in;
            axis = a;
        }
        leave = std::min(leave, out);
    }
    if (axis < 0 || enter < 0 || enter > 1 || !(enter < leave)) return std::nullopt;
    SurfacePoint surface;
    surface.normal = Vec3::Zero();
    surface.normal[axis] = d[axis] > 0 ? Real(-1) : Real(1);
    const Vec3d at = (f + enter * d).cwiseMax(-h).cwiseMin(h);
    surface.point = at.cast<Real>();
    surface.point[axis] = surface.normal[axis] * static_cast<Real>(h[axis]);
    surface.distance = 0;
    return surface;
}

weft::RenderMesh BoxCollider::localRenderMesh() const {
    checkShape();  // nothing to draw for a shape that is refused
    return weft::boxRenderMesh(Vec3::Zero(), halfExtents_.cast<Real>());
}

const weft::SharpFeatures* BoxCollider::sharpFeatures() const {
    if (featuresFor_ != halfExtents_) {
        features_ = weft::SharpFeatures::ofBox(halfExtents_.cast<Real>());
        featuresFor_ = halfExtents_;
    }
    return &features_;
}

}  // namespace tutorial
