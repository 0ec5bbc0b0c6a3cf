#include "ParticleSteps.h"

#include "VectorClones.h"

#include <algorithm>

namespace weft::xpbd {

namespace {

static_assert(sizeof(Vec3) == 3 * sizeof(Real), "a Vec3 is three floats, with no padding");

// Particles per block: their inverse masses are spread to one per float on the stack.
constexpr std::size_t kBlock = 64;

Real* flat(Vec3* p) { return p->data(); }
const Real* flat(const Vec3* p) { return p->data(); }

void spreadPerCoordinate(const Real* __restrict w, Real* __restrict perFloat, std::size_t count) {
    for (std::size_t i = 0; i < count; ++i) {
        const Real wi = w[i];
        perFloat[3 * i] = wi;
        perFloat[3 * i + 1] = wi;
        perFloat[3 * i + 2] = wi;
    }
}

// Every value a select takes is loaded before it: a load in one arm alone would be one the
// compiler may not move out of its branch, and the loop would stay scalar.
inline void predictFlat(Real h, const Real* __restrict g, const Real* __restrict w,
                        const Real* __restrict f, Real* __restrict x, Real* __restrict v,
                        Real* __restrict previous, std::size_t floats) {
    // Two loops of one select each: with both in one loop GCC 12 left it scalar.
    for (std::size_t j = 0; j < floats; ++j) {
        previous[j] = x[j];
        const Real moved = v[j] + h * (w[j] * f[j] + g[j]);
        v[j] = w[j] != Real(0) ? moved : Real(0);
    }
    for (std::size_t j = 0; j < floats; ++j) {
        const Real x0 = x[j], moved = x0 + h * v[j];
        x[j] = w[j] != Real(0) ? moved : x0;
    }
}

inline void velocitiesFlat(Real scale, const Real* __restrict w, const Real* __restrict x,
                           const Real* __restrict previous, Real* __restrict v,
                           std::size_t floats) {
    for (std::size_t j = 0; j < floats; ++j) {
        const Real fresh = (x[j] - previous[j]) * scale, v0 = v[j];
        v[j] = w[j] != Real(0) ? fresh : v0;
    }
}

}  // namespace

WEFT_VECTOR_CLONES void predictParticles(Real h, const Vec3& g, const Real* invMass,
                                         const Vec3* force, Vec3* x, Vec3* v, Vec3* previous,
                                         std::size_t begin, std::size_t end) {
    alignas(64) Real gravity[3 * kBlock], w[3 * kBlock];
    for (std::size_t j = 0; j < 3 * kBlock; ++j) gravity[j] = g[int(j % 3)];
    for (std::size_t first = begin; first < end; first += kBlock) {
        const std::size_t count = std::min(kBlock, end - first);
        spreadPerCoordinate(invMass + first, w, count);
        predictFlat(h, gravity, w, flat(force + first), flat(x + first), flat(v + first),
                    flat(previous + first), 3 * count);
    }
}

WEFT_VECTOR_CLONES void velocitiesFromMotion(Real scale, const Real* invMass, const Vec3* x,
                                             const Vec3* previous, Vec3* v, std::size_t begin,
                                             std::size_t end) {
    alignas(64) Real w[3 * kBlock];
    for (std::size_t first = begin; first < end; first += kBlock) {
        const std::size_t count = std::min(kBlock, end - first);
        spreadPerCoordinate(invMass + first, w, count);
        velocitiesFlat(scale, w, flat(x + first), flat(previous + first), flat(v + first),
                       3 * count);
    }
}

}  // namespace weft::xpbd
