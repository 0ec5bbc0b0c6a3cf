#include "Aerodynamics.h"

#include "WindArrows.h"

#include <weft/Cloth.h>
#include <weft/ForceJacobian.h>
#include <weft/Parallel.h>

namespace weft::aerodynamics {

namespace {

// Triangles per part of a parallel loop: with turbulence each costs a few hundred
// nanoseconds, so a part of this size is worth waking a thread for.
constexpr std::size_t kTriangleGrain = 256;

}  // namespace

Aerodynamics::Aerodynamics() {
    params()
        .real("density", density_, 1.225)
        .range(0.0, 1e5)
        .unit("kg/m³")
        .group("Air")
        .help("Density rho of the air (1.225 kg/m³ at sea level and 15 °C; water is 1000).");
    params()
        .real("drag_coefficient", dragCoefficient_, 1.0)
        .range(0.0, 1e3)
        .group("Air")
        .help("C_d: the drag of a triangle is 1/2 rho C_d A |cos theta| |v_rel|² against its "
              "motion through the air (a flat plate face-on: about 1.2).");
    params()
        .real("lift_coefficient", liftCoefficient_, 0.0)
        .range(0.0, 1e3)
        .group("Air")
        .help("C_l: the lift 1/2 rho C_l A |v_rel|² cos theta sin theta across the motion, "
              "largest at 45°, none face-on or edge-on. 0 (the default) leaves drag alone; "
              "about 1 makes a flag flutter.");
    params()
        .vec3("wind", wind_, Vec3d(0, 0, 0))
        .unit("m/s")
        .group("Wind")
        .help("Mean velocity of the air; 0 is still air, through which the cloth's own motion "
              "is braked.");
    params()
        .real("gust_amplitude", gustAmplitude_, 0.0)
        .range(0.0, 1e3)
        .unit("m/s")
        .group("Wind")
        .help("A gust A sin(2 pi f t) added along the mean wind, everywhere at once.");
    params()
        .real("gust_frequency", gustFrequency_, 0.5)
        .range(0.0, 1000.0)
        .unit("Hz")
        .group("Wind")
        .help("Frequency f of the gust.");
    params()
        .real("turbulence", turbulence_, 0.0)
        .range(0.0, 10.0)
        .group("Turbulence")
        .help("Turbulence intensity: the root mean square of each component of the turbulent "
              "velocity as a fraction of the mean wind's speed (0.1 to 0.3 near the ground). "
              "Curl noise, divergence-free, carried along by the mean wind.");
    params()
        .real("turbulence_length", turbulenceLength_, 1.0)
        .range(1e-3, 1e4)
        .unit("m")
        .group("Turbulence")
        .help("Length scale of the eddies: their wavelengths lie between half and twice it.");
    params()
        .real("turbulence_time", turbulenceTime_, 2.0)
        .range(1e-3, 1e4)
        .unit("s")
        .group("Turbulence")
        .help("Time scale over which an eddy changes as it travels with the wind.");
    params()
        .integer("seed", seed_, 1)
        .range(0, 2147483647)
        .group("Turbulence")
        .help("Chooses the turbulent field: the same seed gives the same field, bit for bit, "
              "on any number of threads.");
}

WindSettings Aerodynamics::windSettings() const {
    WindSettings s;
    s.wind = wind_;
    s.gustAmplitude = gustAmplitude_;
    s.gustFrequency = gustFrequency_;
    s.turbulence = turbulence_;
    s.turbulenceLength = turbulenceLength_;
    s.turbulenceTime = turbulenceTime_;
    s.seed = std::uint64_t(seed_);
    return s;
}

AirCoefficients Aerodynamics::coefficients() const {
    return AirCoefficients{0.5 * density_ * dragCoefficient_, 0.5 * density_ * liftCoefficient_};
}

void Aerodynamics::attach(Cloth& cloth) {
    time_ = 0;
    triangleForce_.assign(cloth.triangles.size(), Vec3d::Zero());
}

Aerodynamics::TriangleState Aerodynamics::triangleState(const Cloth& cloth, std::size_t t,
                                                        const WindField::Instant& air) {
    const auto& [a, b, c] = cloth.triangles.v[t];
    const Vec3d xa = cloth.x[a].cast<double>(), xb = cloth.x[b].cast<double>(),
                xc = cloth.x[c].cast<double>();
    // In double, the mean of three equal velocities is that velocity exactly: a cloth moving
    // with a uniform wind has no relative velocity at all.
    const Vec3d mean =
        (cloth.v[a].cast<double>() + cloth.v[b].cast<double>() + cloth.v[c].cast<double>()) / 3;
    const Vec3d centroid = (xa + xb + xc) / 3;
    return TriangleState{(xb - xa).cross(xc - xa), mean - air.velocity(centroid)};
}

void Aerodynamics::addForces(const StepContext& context, Cloth& cloth) {
    time_ = context.time;
    if (!(field_.settings() == windSettings())) field_ = WindField(windSettings());
    const WindField::Instant field = field_.at(context.time);
    const AirCoefficients air = coefficients();
    const std::size_t triangles = cloth.triangles.size();
    triangleForce_.resize(triangles);
    const std::vector<Real>& invMass = cloth.invMass;
    parallelFor(
        context.threads, triangles,
        [&](std::size_t begin, std::size_t end) {
            for (std::size_t t = begin; t < end; ++t) {
                const auto& corners = cloth.triangles.v[t];
                // A triangle held at all three corners gives its force to no one.
                if (invMass[corners[0]] == 0 && invMass[corners[1]] == 0 &&
                    invMass[corners[2]] == 0) {
                    triangleForce_[t].setZero();
                    continue;
                }
                const TriangleState s = triangleState(cloth, t, field);
                triangleForce_[t] = triangleAirForce(s.areaNormal, s.relativeVelocity, air);
            }
        },
        kTriangleGrain);
    std::vector<Vec3>& force = cloth.force;
    for (std::size_t t = 0; t < triangles; ++t) {
        const Vec3 share = (triangleForce_[t] / 3).cast<Real>();
        for (Index p : cloth.triangles.v[t])
            if (invMass[p] > 0) force[p] += share;
    }
}

bool Aerodynamics::addJacobians(const StepContext& context, const Cloth& cloth,
                                ForceJacobian& jacobian) const {
    const WindField::Instant field = WindField(windSettings()).at(context.time);
    const AirCoefficients air = coefficients();
    const std::size_t triangles = cloth.triangles.size();
    std::vector<Mat3> drag(triangles);
    parallelFor(
        context.threads, triangles,
        [&](std::size_t begin, std::size_t end) {
            for (std::size_t t = begin; t < end; ++t) {
                const TriangleState s = triangleState(cloth, t, field);
                drag[t] = triangleDragJacobian(s.areaNormal, s.relativeVelocity, air);
            }
        },
        kTriangleGrain);
    const std::vector<Real>& invMass = cloth.invMass;
    for (std::size_t t = 0; t < triangles; ++t) {
        if (drag[t].isZero(0)) continue;
        const auto& corners = cloth.triangles.v[t];
        const Mat3 onEach = drag[t] / Real(3), perPair = drag[t] / Real(9);
        for (Index p : corners)
            if (invMass[p] > 0) jacobian.blocks.push_back({p, Mat3::Zero(), onEach});
        for (int e = 0; e < 3; ++e) {
            const Index i = corners[e], j = corners[(e + 1) % 3];
            if (invMass[i] > 0 || invMass[j] > 0)
                jacobian.pairs.push_back({i, j, Mat3::Zero(), perPair});
        }
    }
    return true;
}

void Aerodynamics::addOverlay(const Cloth& cloth, OverlayShapes& shapes) const {
    addWindArrows(WindField(windSettings()), time_, cloth, shapes);
}

Vec3d Aerodynamics::airVelocity(const Vec3d& x, double t) const {
    return WindField(windSettings()).velocity(x, t);
}

}  // namespace weft::aerodynamics
