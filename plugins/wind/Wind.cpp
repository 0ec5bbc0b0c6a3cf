#include "Wind.h"

#include <weft/Cloth.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace weft::wind {

Wind::Wind() {
    params()
        .vec3("force", force_, Vec3d(0.002, 0, 0.0008))
        .unit("N")
        .group("Wind")
        .help("Steady force added to every free particle.");
    params()
        .real("gust_amplitude", gustAmplitude_, 0.0)
        .min(0.0)
        .unit("N")
        .group("Gust")
        .help("Amplitude A of the gust F(t) = force + A sin(2 pi f t) force / |force|; "
              "0 is a steady wind.");
    params()
        .real("gust_frequency", gustFrequency_, 0.5)
        .range(0.0, 1000.0)
        .unit("Hz")
        .group("Gust")
        .help("Frequency f of the sinusoidal gust along the wind's direction.");
}

Vec3d Wind::forceAt(double t) const {
    const double strength = force_.norm();
    // Without a steady force the gust has no direction to blow along.
    if (gustAmplitude_ == 0 || strength == 0) return force_;
    const double gust = gustAmplitude_ * std::sin(2 * std::numbers::pi * gustFrequency_ * t);
    return force_ + (gust / strength) * force_;
}

void Wind::addForces(const StepContext& context, Cloth& cloth) {
    const Vec3 f = forceAt(context.time).cast<Real>();
    const std::vector<Real>& invMass = cloth.invMass;
    std::vector<Vec3>& force = cloth.force;
    const std::size_t n = cloth.particleCount();
    for (std::size_t p = 0; p < n; ++p)
        if (invMass[p] > Real(0)) force[p] += f;
}

void Wind::addOverlay(const Cloth& cloth, OverlayShapes& shapes) const {
    const double strength = force_.norm();
    if (!(strength > 0) || cloth.particleCount() == 0) return;
    // The force is newtons per particle, far too small to draw to scale: the arrow shows its
    // direction, a third of the cloth's size long, centred just above the cloth.
    Eigen::AlignedBox<Real, 3> box;
    for (const Vec3& x : cloth.x) box.extend(x);
    const Real size = std::max(box.diagonal().norm(), Real(0.1));
    const Vec3 direction = (force_ / strength).cast<Real>();
    const Vec3 above(box.center().x(), box.max().y() + Real(0.08) * size, box.center().z());
    const Vec3 from = above - Real(size / 6) * direction;
    shapes.arrows.push_back({from, from + Real(size / 3) * direction, Vec3(0.4f, 0.75f, 0.95f)});
}

}  // namespace weft::wind
