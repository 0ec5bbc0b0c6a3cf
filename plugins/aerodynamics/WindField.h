#pragma once
// The air's velocity around the cloth: a mean wind, a gust along it and turbulence on top,
//     u(x, t) = wind + A sin(2 pi f t) wind / |wind| + I |wind| n(x - wind t, t),
// with n the unit curl noise of CurlNoise.h (root mean square 1 per component, no
// divergence). The turbulence is carried along by the mean wind, Taylor's frozen-turbulence
// hypothesis (1938): an eddy passes a point at the wind's speed, so a flag feels gusts as
// often as the wind brings them, while the eddies themselves change over the time scale. A
// shift of the argument keeps the divergence zero, and the gust is uniform in space, so the
// whole field stays divergence-free. Without a mean wind there is no direction for the gust
// and no speed for the turbulence's intensity: the air is still.

#include "CurlNoise.h"

#include <weft/Types.h>

#include <cstdint>
#include <optional>

namespace weft::aerodynamics {

struct WindSettings {
    Vec3d wind = Vec3d::Zero();   // mean velocity, m/s
    double gustAmplitude = 0;     // m/s, along the mean wind
    double gustFrequency = 0.5;   // Hz
    double turbulence = 0;        // root mean square per component / |wind|
    double turbulenceLength = 1;  // m
    double turbulenceTime = 2;    // s
    std::uint64_t seed = 1;

    bool operator==(const WindSettings&) const = default;
};

class WindField {
public:
    explicit WindField(const WindSettings& settings);

    // The field at one time, for many points (the centroids of a step's triangles).
    class Instant {
    public:
        Vec3d velocity(const Vec3d& x) const;

    private:
        friend class WindField;
        Vec3d uniform_ = Vec3d::Zero();  // the wind and the gust
        double turbulenceSpeed_ = 0;     // I |wind|, m/s
        std::optional<CurlNoise::Frozen> noise_;
    };
    Instant at(double t) const;

    Vec3d velocity(const Vec3d& x, double t) const { return at(t).velocity(x); }
    // The speed the field rarely exceeds, for drawing it to scale: the mean wind, the gust
    // and three standard deviations of turbulence in one direction.
    double typicalMaxSpeed() const;
    bool still() const { return settings_.wind.isZero(0); }
    const WindSettings& settings() const { return settings_; }

private:
    WindSettings settings_;
    Vec3d direction_ = Vec3d::Zero();  // of the mean wind; zero without one
    std::optional<CurlNoise> noise_;   // only with turbulence
};

}  // namespace weft::aerodynamics
