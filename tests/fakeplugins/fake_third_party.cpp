#include "ThirdPartyComponents.h"

#include <weft/PluginApi.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace third_party {

using weft::Index;
using weft::Real;
using weft::Vec3;

Clamps::Clamps() {
    params().intList("held", held_, {}).min(0).group("Clamps").help("Vertices held by a peg.");
}

void Clamps::check(const weft::Cloth& cloth, Index vertex, const char* what) const {
    if (vertex < 0 || static_cast<std::size_t>(vertex) >= cloth.particleCount())
        throw weft::ParameterError(name() + "." + what + ": no vertex " + std::to_string(vertex));
}

void Clamps::attach(weft::Cloth& cloth) {
    for (std::int64_t v : held_) check(cloth, static_cast<Index>(v), "held");
    for (Index p : clamped_)
        if (static_cast<std::size_t>(p) < cloth.particleCount()) cloth.unpin(p);
    clamped_.assign(held_.begin(), held_.end());
    for (Index p : clamped_) cloth.pin(p);
    glides_.clear();
}

void Clamps::project(const weft::StepContext& context, weft::Cloth& cloth) {
    const double end = context.time + double(context.dt);
    for (const Glide& g : glides_) {
        const double f = std::clamp((end - g.start) / g.duration, 0.0, 1.0);
        cloth.x[g.particle] = g.from + Real(f) * g.by;
        cloth.v[g.particle] = f < 1 ? Vec3(g.by / Real(g.duration)) : Vec3(Vec3::Zero());
    }
    std::erase_if(glides_, [&](const Glide& g) {
        return end + 1e-3 * double(context.dt) >= g.start + g.duration;
    });
}

void Clamps::pin(weft::Cloth& cloth, Index vertex) {
    check(cloth, vertex, "pin");
    if (std::find(held_.begin(), held_.end(), vertex) == held_.end()) held_.push_back(vertex);
    if (!holds(vertex)) clamped_.push_back(vertex);
    cloth.pin(vertex);
    params().touch();
}

void Clamps::unpin(weft::Cloth& cloth, Index vertex) {
    if (!holds(vertex))
        throw weft::ParameterError(name() + ": vertex " + std::to_string(vertex) + " has no peg");
    std::erase(held_, vertex);
    std::erase(clamped_, vertex);
    std::erase_if(glides_, [&](const Glide& g) { return g.particle == vertex; });
    cloth.unpin(vertex);
    params().touch();
}

void Clamps::release(weft::Cloth& cloth) {
    for (Index p : clamped_) cloth.unpin(p);
    clamped_.clear();
    glides_.clear();
}

void Clamps::move(weft::Cloth& cloth, double time, std::optional<Index> vertex, const Vec3& offset,
                  double duration) {
    if (vertex && !holds(*vertex))
        throw weft::ParameterError(name() + ": vertex " + std::to_string(*vertex) + " has no peg");
    const std::vector<Index> moved = vertex ? std::vector<Index>{*vertex} : clamped_;
    for (Index p : moved) {
        std::erase_if(glides_, [&](const Glide& g) { return g.particle == p; });
        if (duration > 0) {
            glides_.push_back({p, cloth.x[p], offset, time, duration});
        } else {
            cloth.x[p] += offset;
        }
    }
}

void Clamps::pinOnly(const std::vector<Index>& vertices) {
    held_.assign(vertices.begin(), vertices.end());
    params().touch();
}

Disc::Disc() {
    params().vec3("centre", centre_, weft::Vec3d(0, 0, 0)).unit("m").group("Disc").help("Centre.");
    params().real("radius", radius_, 0.5).range(1e-3, 1e3).unit("m").group("Disc").help("Radius.");
}

void Disc::resolve(const weft::StepContext&, weft::Cloth& cloth) {
    const Vec3 c = centre_.cast<Real>();
    const Real r2 = Real(radius_ * radius_);
    for (std::size_t p = 0; p < cloth.particleCount(); ++p) {
        if (cloth.invMass[p] == 0) continue;
        const Vec3 q = cloth.x[p] - c;
        if (q.x() * q.x() + q.z() * q.z() > r2 || q.y() >= 0 || q.y() < Real(-0.05)) continue;
        cloth.x[p].y() = c.y();
        cloth.v[p].y() = std::max(cloth.v[p].y(), Real(0));
    }
}

Real Disc::signedDistance(const Vec3& p) const {
    const Vec3 q = p - centre_.cast<Real>();
    const Real beyond = std::max(std::hypot(q.x(), q.z()) - Real(radius_), Real(0));
    return std::hypot(beyond, q.y());
}

weft::RenderMesh Disc::renderMesh() const {
    weft::RenderMesh mesh;
    const Vec3 c = centre_.cast<Real>(), up = Vec3::UnitY();
    const std::uint32_t middle = mesh.addVertex(c, up);
    constexpr int kSegments = 64;
    for (int k = 0; k < kSegments; ++k) {
        const double a = 2 * 3.14159265358979 * k / kSegments;
        mesh.addVertex(c + Real(radius_) * Vec3(Real(std::cos(a)), 0, Real(-std::sin(a))), up);
    }
    for (std::uint32_t k = 0; k < kSegments; ++k)
        mesh.triangles.push_back({middle, 1 + k, 1 + (k + 1) % kSegments});
    return mesh;
}

void Disc::addOverlay(const weft::Cloth&, weft::OverlayShapes& shapes) const {
    const Vec3 c = centre_.cast<Real>();
    shapes.arrows.push_back({c, c + Real(radius_) * Vec3::UnitY(), Vec3(0.1f, 0.9f, 0.2f)});
}

Tendons::Tendons() {
    params()
        .real("tension", tension_, 1.0)
        .range(0, 1e6)
        .group("Tendons")
        .help("Stiffness factor.");
    params()
        .real("friction", friction_, 1.0)
        .range(0, 1e6)
        .group("Tendons")
        .help("Damping factor.");
}

void Tendons::addForces(const weft::StepContext&, weft::Cloth& cloth) {
    const weft::SpringArrays& s = cloth.springs;
    for (std::size_t k = 0; k < s.size(); ++k) {
        const Index i = s.i[k], j = s.j[k];
        const Vec3 delta = cloth.x[j] - cloth.x[i];
        const Real length = delta.norm();
        if (!(length > 0)) continue;
        const Vec3 d = delta / length;
        const Real magnitude = Real(tension_) * s.stiffness[k] * (length - s.restLength[k]) +
                               Real(friction_) * s.damping[k] * (cloth.v[j] - cloth.v[i]).dot(d);
        cloth.force[i] += magnitude * d;
        cloth.force[j] -= magnitude * d;
    }
}

}  // namespace third_party

static void registerThirdParty(weft::ComponentRegistrar& registrar) {
    registrar.add<third_party::Clamps>("clamps", "Clothes pegs holding vertices.");
    registrar.add<third_party::Disc>("disc", "A round table top.");
    registrar.add<third_party::Tendons>("tendons", "The cloth's springs under another name.");
}

WEFT_PLUGIN("fake_third_party", "1.0.0", "Roles taken by a plugin of another vendor",
            registerThirdParty)
