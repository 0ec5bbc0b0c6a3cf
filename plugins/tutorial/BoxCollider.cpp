#include "BoxCollider.h"

#include <weft/Cloth.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace tutorial {

using weft::Real;
using weft::Vec3;
using weft::Vec3d;

BoxCollider::BoxCollider() {
    params()
        .vec3("center", center_, Vec3d(0, -1, 0))
        .unit("m")
        .group("Box")
        .help("Centre of the box.");
    params()
        .vec3("half_extents", halfExtents_, Vec3d(0.5, 0.5, 0.5))
        .unit("m")
        .group("Box")
        .help("Half its size along x, y and z; each must be positive.");
    // response, mu (the friction coefficient), restitution and thickness, as on every
    // collider of the standard plugins.
    response_.declare(params(), "stop particles inside and put them on the nearest face");

    weft::ParamSpec offset;
    offset.name = "offset";
    offset.type = weft::ParamType::Vec3;
    offset.defaultValue = Vec3d(0, 0, 0);
    offset.unit = "m";
    offset.help = "Displacement of the box.";
    addAction(weft::Action{"move",
                           "Moves the box by an offset (the cloth stays where it is).",
                           {offset},
                           [this](weft::ActionContext&, const weft::ActionArgs& args) {
                               params().set("center", center_ + std::get<Vec3d>(args.at("offset")));
                           }});
}

void BoxCollider::checkHalfExtents() const {
    if (!(halfExtents_.minCoeff() > 0)) {
        throw weft::ParameterError(
            name(), "half_extents",
            "[" + std::to_string(halfExtents_.x()) + ", " + std::to_string(halfExtents_.y()) +
                ", " + std::to_string(halfExtents_.z()) +
                "] is not a box; expected three half sizes greater than 0 m");
    }
}

void BoxCollider::attach(weft::Cloth&) { checkHalfExtents(); }

Real BoxCollider::signedDistance(const Vec3& p) const {
    // d > 0 along an axis where p is beyond the slab of that axis.
    const Vec3d d = (p.cast<double>() - center_).cwiseAbs() - halfExtents_;
    const double outside = d.cwiseMax(0.0).norm();
    const double inside = std::min(d.maxCoeff(), 0.0);
    return static_cast<Real>(outside + inside);
}

weft::RenderMesh BoxCollider::renderMesh() const {
    if (!(halfExtents_.minCoeff() > 0)) return {};  // attach() reports it; nothing to draw
    return weft::boxRenderMesh(center_.cast<Real>(), halfExtents_.cast<Real>());
}

void BoxCollider::resolve(const weft::StepContext& context, weft::Cloth& cloth) {
    checkHalfExtents();  // a panel may have changed it since attach()
    const Vec3 c = center_.cast<Real>();
    const Vec3 h = halfExtents_.cast<Real>();
    const Real thickness = static_cast<Real>(response_.thickness);
    const Vec3 reach = h + Vec3::Constant(thickness);
    const bool stop = response_.kind == weft::ContactResponse::Kind::Stop;
    const Real mu = static_cast<Real>(response_.mu);
    const Real e = static_cast<Real>(response_.restitution);
    const std::size_t count = cloth.particleCount();
    for (std::size_t p = 0; p < count; ++p) {
        if (cloth.invMass[p] == Real(0)) continue;
        const Vec3 q = cloth.x[p] - c;
        // Cheap rejection: outside the box grown by the thickness on every side.
        if ((q.cwiseAbs() - reach).maxCoeff() >= Real(0)) continue;
        Vec3 n = Vec3::Zero();
        Vec3 surface;
        const Vec3 d = q.cwiseAbs() - h;
        if (d.maxCoeff() <= Real(0)) {
            // Inside: out through the face it is nearest to (the largest d, least negative).
            int axis = 0;
            d.maxCoeff(&axis);
            n[axis] = q[axis] < Real(0) ? Real(-1) : Real(1);
            surface = q;
            surface[axis] = n[axis] * h[axis];
        } else {
            // Outside but within the thickness: from the nearest point of the surface.
            surface = q.cwiseMax(-h).cwiseMin(h);
            const Vec3 away = q - surface;
            const Real distance = away.norm();
            if (distance >= thickness) continue;  // beyond a rounded edge or corner
            n = away / distance;
        }
        cloth.x[p] = c + surface + thickness * n;
        if (stop) {
            cloth.v[p].setZero();
            cloth.force[p].setZero();
        } else {
            weft::respondToContact(cloth.x[p], cloth.v[p], n, mu, e, context.dt);
        }
    }
}

}  // namespace tutorial
