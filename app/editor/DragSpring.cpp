#include "DragSpring.h"

#include <weft/Cloth.h>

#include <algorithm>
#include <cmath>

namespace weft::editor {

DragSpringSettings DragSpringSettings::clamped() const {
    DragSpringSettings s;
    if (std::isfinite(stiffness)) s.stiffness = std::clamp(stiffness, kMinStiffness, kMaxStiffness);
    if (std::isfinite(maxForce)) s.maxForce = std::clamp(maxForce, kMinForce, kMaxForce);
    return s;
}

std::vector<Index> dragPatch(const Cloth& cloth, Index particle, double maxForce, double dt) {
    const std::size_t n = cloth.particleCount();
    if (particle < 0 || std::size_t(particle) >= n) return {};
    const std::vector<Vec3>& rest = cloth.restX.size() == n ? cloth.restX : cloth.x;
    double structural = 0;
    std::size_t count = 0;
    for (std::size_t s = 0; s < cloth.springs.size(); ++s)
        if (cloth.springs.kind[s] == SpringKind::Structural) {
            structural += cloth.springs.restLength[s];
            ++count;
        }
    const double spacing = count ? structural / double(count) : 0.0;
    const double radius = 1.5 * spacing;
    const double acceleration = dt > 0 ? kPatchStepFraction * spacing / (dt * dt) : 0.0;
    const double minMass = acceleration > 0 ? std::max(maxForce, 0.0) / acceleration : 0.0;
    std::vector<std::pair<double, Index>> byDistance;
    byDistance.reserve(n);
    const Vec3 centre = rest[particle];
    for (std::size_t j = 0; j < n; ++j)
        byDistance.emplace_back(Index(j) == particle ? -1.0 : double((rest[j] - centre).norm()),
                                Index(j));
    std::sort(byDistance.begin(), byDistance.end());
    std::vector<Index> patch;
    double mass = 0;
    for (const auto& [distance, j] : byDistance) {
        if (distance > radius && mass >= minMass) break;
        patch.push_back(j);
        if (cloth.invMass[j] != 0) mass += cloth.mass[j];
    }
    return patch;
}

Vec3 dragSpringForce(const Vec3& x, const Vec3& v, const Vec3& target, Real mass, Real h,
                     const DragSpringSettings& settings) {
    if (!(mass > 0) || !(h > 0) || !x.allFinite() || !v.allFinite() || !target.allFinite())
        return Vec3::Zero();
    const DragSpringSettings s = settings.clamped();
    const double m = mass, dt = h, k = s.stiffness;
    const double c = 2.0 * std::sqrt(k * m);  // critical damping of the particle alone
    // Backward Euler on m dv/dt = k (target - x) - c v: v' = v + dt/m (k (target - x - dt v')
    // - c v'), and F = m (v' - v) / dt.
    const double denominator = 1.0 + dt * c / m + dt * dt * k / m;
    const Eigen::Vector3d pull = k * (target - x).cast<double>() - (c + dt * k) * v.cast<double>();
    Eigen::Vector3d force = pull / denominator;
    const double length = force.norm();
    if (length > s.maxForce) force *= s.maxForce / length;
    return force.cast<Real>();
}

}  // namespace weft::editor
