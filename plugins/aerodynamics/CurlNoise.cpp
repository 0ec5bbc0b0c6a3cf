#include "CurlNoise.h"

#include "Cosine.h"

#include <cmath>
#include <numbers>

namespace weft::aerodynamics {

namespace {

// SplitMix64: a 64-bit state advanced by a constant and mixed; every seed, 0 included, gives
// a full-period sequence.
class SplitMix64 {
public:
    explicit SplitMix64(std::uint64_t seed) : state_(seed) {}

    std::uint64_t next() {
        std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    // Uniform in [0, 1): the top 53 bits as a double's mantissa.
    double uniform() { return double(next() >> 11) * 0x1.0p-53; }

private:
    std::uint64_t state_;
};

// A direction uniform on the unit sphere (Archimedes: z uniform in [-1, 1]).
Vec3d unitVector(SplitMix64& random) {
    const double z = 2 * random.uniform() - 1;
    const double angle = 2 * std::numbers::pi * random.uniform();
    const double r = std::sqrt(std::max(0.0, 1 - z * z));
    return Vec3d(r * std::cos(angle), r * std::sin(angle), z);
}

}  // namespace

CurlNoise::CurlNoise(std::uint64_t seed, double length, double time) {
    SplitMix64 random(seed);
    const double k0 = 2 * std::numbers::pi / length;
    const double w0 = 2 * std::numbers::pi / time;
    modes_.reserve(kModes);
    double meanSquare = 0;  // of |u| over space: each mode gives |amplitude|^2 / 2
    for (int m = 0; m < kModes; ++m) {
        Mode mode;
        const double scale = std::exp2(2 * random.uniform() - 1);  // wavelength length / scale
        const Vec3d direction = unitVector(random);
        mode.k = (k0 * scale) * direction;
        // The potential's amplitude a, any direction; only its part across k survives the
        // curl. A direction nearly along k would leave almost nothing: draw again.
        Vec3d across = direction.cross(unitVector(random));
        while (across.norm() < 0.1) across = direction.cross(unitVector(random));
        mode.amplitude = std::pow(scale, -1.0 / 3.0) * across.normalized();
        mode.omega = w0 * (0.5 + random.uniform());
        mode.phase = 2 * std::numbers::pi * random.uniform();
        meanSquare += 0.5 * mode.amplitude.squaredNorm();
        modes_.push_back(mode);
    }
    // Three components share the mean square: one each has a root mean square of 1.
    const double normalise = std::sqrt(3 / meanSquare);
    for (Mode& mode : modes_) mode.amplitude *= normalise;
}

CurlNoise::Frozen CurlNoise::at(double t, const Vec3d& drift) const {
    Frozen frozen;
    for (int m = 0; m < kModes; ++m) {
        const Mode& mode = modes_[std::size_t(m)];
        frozen.kx_[m] = mode.k.x();
        frozen.ky_[m] = mode.k.y();
        frozen.kz_[m] = mode.k.z();
        // k . (x - drift t) + w t + phi = k . x + (w - k . drift) t + phi, the constant part
        // brought into [-pi, pi] so that the per-point phases stay small.
        frozen.phase_[m] =
            std::remainder((mode.omega - mode.k.dot(drift)) * t + mode.phase, 2 * std::numbers::pi);
        frozen.ax_[m] = mode.amplitude.x();
        frozen.ay_[m] = mode.amplitude.y();
        frozen.az_[m] = mode.amplitude.z();
    }
    return frozen;
}

Vec3d CurlNoise::Frozen::velocity(const Vec3d& x) const {
    double arguments[kModes], c[kModes];
    for (int m = 0; m < kModes; ++m)
        arguments[m] = kx_[m] * x.x() + ky_[m] * x.y() + kz_[m] * x.z() + phase_[m];
    cosines(arguments, c, kModes);
    double u = 0, v = 0, w = 0;
    for (int m = 0; m < kModes; ++m) {
        u += c[m] * ax_[m];
        v += c[m] * ay_[m];
        w += c[m] * az_[m];
    }
    return Vec3d(u, v, w);
}

}  // namespace weft::aerodynamics
