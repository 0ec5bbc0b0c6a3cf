#pragma once
// Turbulence that is divergence-free by construction: the curl of a random vector potential
// (Bridson, Hourihan and Nordenstam 2007, "Curl-noise for procedural fluid flow"). Air at the
// speeds of wind is all but incompressible, and a field without divergence neither piles the
// air up nor empties a region of it, so a cloth in it is pushed about as in a real gust.
//
// The potential is a sum of random Fourier modes, the synthetic turbulence of Kraichnan
// (1970, "Diffusion by a random velocity field") that Stam and Fiume (1993, "Turbulent wind
// fields for gaseous phenomena") used for wind in graphics:
//     psi(x, t) = sum_m a_m sin(k_m . x + w_m t + phi_m),
//     u(x, t)   = curl psi = sum_m (k_m x a_m) cos(k_m . x + w_m t + phi_m).
// Each term of u is a plane wave whose amplitude k_m x a_m is perpendicular to its wave
// vector k_m, so its divergence, -(k_m . (k_m x a_m)) sin(...), is zero exactly: u is
// divergence-free at every point, not only on average or up to a grid's error. The field is
// smooth (every derivative exists), spatially coherent over the length scale and changes over
// the time scale.
//
// Modes: wave vectors in directions uniform on the sphere, with wavelengths spread
// log-uniformly over [length / 2, 2 length]; amplitudes proportional to k^(-1/3), Kolmogorov's
// inertial range (the energy k E(k) in a band of log k falls as k^(-2/3)); angular frequencies
// 2 pi / time times a factor in [0.5, 1.5]; random phases. The amplitudes are then scaled so
// that each velocity component has a root mean square of exactly 1 over space: the caller
// multiplies by the speed it wants.
//
// Every random number comes from SplitMix64 (Steele, Lea and Flood 2014) seeded by `seed`,
// turned into doubles by this code rather than by a standard-library distribution (whose
// algorithm the C++ standard leaves to each library), and the cosines are the plugin's own
// (Cosine.h): one seed gives the same field on every thread count and run, whichever
// standard library the plugin was built with.

#include <weft/Types.h>

#include <cstdint>
#include <vector>

namespace weft::aerodynamics {

class CurlNoise {
public:
    static constexpr int kModes = 32;

    // length: the field's length scale (m, > 0); time: its time scale (s, > 0).
    CurlNoise(std::uint64_t seed, double length, double time);

    // The field at one time, carried along by a uniform `drift` velocity (u(x - drift t, t)),
    // for evaluating at many points: each mode's phase at that time, (w_m - k_m . drift) t +
    // phi_m, is reduced once, so that a point costs one cosine per mode.
    class Frozen {
    public:
        // The velocity at x, m/s per unit of root mean square speed per component.
        Vec3d velocity(const Vec3d& x) const;

    private:
        friend class CurlNoise;
        // Structure of arrays, so that the loop over modes reads each array in order.
        double kx_[kModes], ky_[kModes], kz_[kModes], phase_[kModes];
        double ax_[kModes], ay_[kModes], az_[kModes];
    };
    Frozen at(double t, const Vec3d& drift) const;

private:
    struct Mode {
        Vec3d k;          // wave vector, rad/m
        Vec3d amplitude;  // k x a, perpendicular to k
        double omega;     // rad/s
        double phase;     // rad
    };
    std::vector<Mode> modes_;
};

}  // namespace weft::aerodynamics
