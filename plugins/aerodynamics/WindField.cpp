#include "WindField.h"

#include <cmath>
#include <numbers>

namespace weft::aerodynamics {

WindField::WindField(const WindSettings& settings) : settings_(settings) {
    const double speed = settings_.wind.norm();
    if (speed > 0) direction_ = settings_.wind / speed;
    if (speed > 0 && settings_.turbulence > 0)
        noise_.emplace(settings_.seed, settings_.turbulenceLength, settings_.turbulenceTime);
}

WindField::Instant WindField::at(double t) const {
    Instant instant;
    instant.uniform_ = settings_.wind;
    if (settings_.gustAmplitude != 0)
        instant.uniform_ += settings_.gustAmplitude *
                            std::sin(2 * std::numbers::pi * settings_.gustFrequency * t) *
                            direction_;
    if (noise_) {
        instant.turbulenceSpeed_ = settings_.turbulence * settings_.wind.norm();
        instant.noise_ = noise_->at(t, settings_.wind);
    }
    return instant;
}

Vec3d WindField::Instant::velocity(const Vec3d& x) const {
    if (!noise_) return uniform_;
    return uniform_ + turbulenceSpeed_ * noise_->velocity(x);
}

double WindField::typicalMaxSpeed() const {
    const double speed = settings_.wind.norm();
    if (!(speed > 0)) return 0;
    return speed + settings_.gustAmplitude + 3 * settings_.turbulence * speed;
}

}  // namespace weft::aerodynamics
