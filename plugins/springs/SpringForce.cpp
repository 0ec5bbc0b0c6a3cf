#include "SpringForce.h"

#include <weft/Cloth.h>
#include <weft/Parallel.h>
#include <weft/SpringJacobians.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

namespace weft::springs {

namespace {

// Springs are computed in blocks: the scattered loads of the ends go to small contiguous
// arrays first, so that the arithmetic (square root and divisions included) runs as one
// vector loop over the block.
constexpr std::size_t kBlock = 256;

// An AVX2 version of the spring blocks beside the baseline one, picked when the library
// loads: twice the lanes for the square roots and divisions. Neither uses FMA, and the
// vector and scalar forms of each operation round alike, so every version gives the same
// bits.
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define WEFT_SPRING_BLOCK_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define WEFT_SPRING_BLOCK_CLONES
#endif

using ParticleState = SpringForce::ParticleState;
using Lanes = SpringForce::Lanes;

// The cloth's x and v side by side in four-lane records, so that each end of a spring is two
// aligned loads and its differences two vector subtractions.
inline void packOne(const Vec3& x, const Vec3& v, ParticleState& packed) {
    packed.x = Lanes{x.x(), x.y(), x.z(), Real(0)};
    packed.v = Lanes{v.x(), v.y(), v.z(), Real(0)};
}

void packParticles(const Vec3* x, const Vec3* v, std::size_t first, std::size_t last,
                   ParticleState* state) {
    for (std::size_t p = first; p < last; ++p) packOne(x[p], v[p], state[p]);
}

// The seed's formula for one spring, from the differences of its ends' positions (dx, dy,
// dz) and velocities (ux, uy, uz): the force on its i end. The operations and their order
// are those of the formula written with Eigen vectors (d = delta / |delta| per component,
// (kScale k) (l - L0) + (cScale c) (dv . d)), so are the results, bit for bit; and they are
// the same whether the compiler makes a vector loop of this or not.
inline void springForce(Real dx, Real dy, Real dz, Real ux, Real uy, Real uz, Real rest, Real k,
                        Real c, Real kScale, Real cScale, Real& fx, Real& fy, Real& fz) {
    // Three-term sums grouped a + (b + c), as Eigen's norm() and dot() of a Vec3 add.
    const Real length = std::sqrt(dx * dx + (dy * dy + dz * dz));
    const Real nx = dx / length, ny = dy / length, nz = dz / length;
    const Real magnitude =
        kScale * k * (length - rest) + cScale * c * (ux * nx + (uy * ny + uz * nz));
    // Coincident ends give no direction to push along; the spring waits until they part.
    // A bit mask rather than a branch, which would keep the loop from vectorising.
    const std::uint32_t keep = length > Real(0) ? ~0u : 0u;
    fx = std::bit_cast<Real>(std::bit_cast<std::uint32_t>(magnitude * nx) & keep);
    fy = std::bit_cast<Real>(std::bit_cast<std::uint32_t>(magnitude * ny) & keep);
    fz = std::bit_cast<Real>(std::bit_cast<std::uint32_t>(magnitude * nz) & keep);
}

// Springs [first, last), at most kBlock of them: f into out[2 t] and -f into out[2 t + 1]
// for spring first + t.
WEFT_SPRING_BLOCK_CLONES
void springBlock(const SpringArrays& s, const ParticleState* state, Real kScale, Real cScale,
                 std::size_t first, std::size_t last, Lanes* out) {
    alignas(64) ParticleState delta[kBlock];  // xj - xi and vj - vi
    const std::size_t count = last - first;
    const Index* ei = s.i.data() + first;
    const Index* ej = s.j.data() + first;
    for (std::size_t t = 0; t < count; ++t) {
        const ParticleState& a = state[ei[t]];
        const ParticleState& b = state[ej[t]];
        delta[t].x = b.x - a.x;
        delta[t].v = b.v - a.v;
    }
    const Real* rest = s.restLength.data() + first;
    const Real* k = s.stiffness.data() + first;
    const Real* c = s.damping.data() + first;
    alignas(64) Real fx[kBlock], fy[kBlock], fz[kBlock];
    for (std::size_t t = 0; t < count; ++t)
        springForce(delta[t].x[0], delta[t].x[1], delta[t].x[2], delta[t].v[0], delta[t].v[1],
                    delta[t].v[2], rest[t], k[t], c[t], kScale, cScale, fx[t], fy[t], fz[t]);
    for (std::size_t t = 0; t < count; ++t) {
        const Lanes f = {fx[t], fy[t], fz[t], Real(0)};
        out[2 * t] = f;
        // Negation only flips the sign bit: adding -f is exactly subtracting f.
        out[2 * t + 1] = -f;
    }
}

// Springs gathered one by one for the vector loop, at most kBlock of them: their ends'
// differences and their parameters, then their forces on their i ends.
struct GatheredSprings {
    alignas(64) ParticleState delta[kBlock];  // xj - xi and vj - vi
    alignas(64) Real rest[kBlock], k[kBlock], c[kBlock];
    alignas(64) Real fx[kBlock], fy[kBlock], fz[kBlock];

    void gather(std::size_t t, const SpringArrays& s, std::uint32_t spring, const ParticleState& i,
                const ParticleState& j) {
        delta[t].x = j.x - i.x;
        delta[t].v = j.v - i.v;
        rest[t] = s.restLength[spring];
        k[t] = s.stiffness[spring];
        c[t] = s.damping[spring];
    }
    void computeForces(std::size_t count, Real kScale, Real cScale) {
        for (std::size_t t = 0; t < count; ++t)
            springForce(delta[t].x[0], delta[t].x[1], delta[t].x[2], delta[t].v[0], delta[t].v[1],
                        delta[t].v[2], rest[t], k[t], c[t], kScale, cScale, fx[t], fy[t], fz[t]);
    }
    Lanes force(std::size_t t) const { return Lanes{fx[t], fy[t], fz[t], Real(0)}; }
};

// Inner springs one by one, at most kBlock of them: as springBlock, each spring's f and -f
// into its two slots.
WEFT_SPRING_BLOCK_CLONES
void singleBlock(const SpringArrays& s, const ParticleState* state, Real kScale, Real cScale,
                 const SpringLayout::Single* singles, std::size_t count, Lanes* slots) {
    GatheredSprings block;
    for (std::size_t t = 0; t < count; ++t) {
        const std::uint32_t spring = singles[t].spring;
        block.gather(t, s, spring, state[s.i[spring]], state[s.j[spring]]);
    }
    block.computeForces(count, kScale, cScale);
    for (std::size_t t = 0; t < count; ++t) {
        const Lanes f = block.force(t);
        slots[singles[t].slot] = f;
        slots[singles[t].slot + 1] = -f;
    }
}

// A part's halo (`count` particles in increasing order) packed at packed[h], from the cloth's
// arrays, which nothing writes while forces are computed (another part may not have packed
// them yet). Read towards the part's own particles [begin, end): those below it upwards,
// those above it downwards, so that a hardware prefetcher following the reads runs into
// this part's lines rather than on into the other part's.
void packHalo(const Vec3* x, const Vec3* v, const std::uint32_t* particles, std::size_t count,
              std::size_t begin, ParticleState* packed) {
    const auto below =
        std::size_t(std::lower_bound(particles, particles + count, begin) - particles);
    for (std::size_t h = 0; h < below; ++h) packOne(x[particles[h]], v[particles[h]], packed[h]);
    for (std::size_t h = count; h-- > below;) packOne(x[particles[h]], v[particles[h]], packed[h]);
}

// PREFETCHW (x86-64; nothing elsewhere) of the cache lines holding [first, first + size),
// but those up to `lastLine`, asked for just before.
inline void prefetchForWriting(const void* first, std::size_t size, std::uintptr_t& lastLine) {
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
    constexpr std::uintptr_t kLine = 64;
    const auto from = reinterpret_cast<std::uintptr_t>(first);
    const std::uintptr_t last = (from + size - 1) / kLine;
    for (std::uintptr_t line = from / kLine; line <= last; ++line) {
        if (lastLine != ~std::uintptr_t(0) && line <= lastLine) continue;
        // An address inside the range on every line, its first byte on the first.
        const auto* byte = reinterpret_cast<const char*>(std::max(from, line * kLine));
        asm volatile("prefetchw %0" ::"m"(*byte));
    }
    lastLine = last;
#else
    (void)first, (void)size, (void)lastLine;
#endif
}

// Asks for the cache lines of the part's particles that other parts' halos hold, for writing:
// those parts read them at the start of their evaluation, and the integrator writes them once
// every part's forces are done. Asked for here, while this part's springs still run, the
// lines come back meanwhile rather than one by one in the update, each a round trip to the
// other core. Only a hint.
void reclaimShared(const Vec3* x, const Vec3* v, const std::uint32_t* particles,
                   std::size_t count) {
    std::uintptr_t lastX = ~std::uintptr_t(0), lastV = ~std::uintptr_t(0);
    for (std::size_t k = 0; k < count; ++k) {
        prefetchForWriting(x + particles[k], sizeof(Vec3), lastX);
        prefetchForWriting(v + particles[k], sizeof(Vec3), lastV);
    }
}

// The part's own ends of springs across parts, at most kBlock of them, from its packed
// particles and its halo: as singleBlock, but each end's slot gets only its own f or -f.
WEFT_SPRING_BLOCK_CLONES
void crossingBlock(const SpringArrays& s, const ParticleState* state,
                   const SpringLayout::CrossingEnd* ends, std::size_t count, Real kScale,
                   Real cScale, Lanes* slots) {
    GatheredSprings block;
    for (std::size_t t = 0; t < count; ++t)
        block.gather(t, s, ends[t].spring, state[ends[t].i], state[ends[t].j]);
    block.computeForces(count, kScale, cScale);
    for (std::size_t t = 0; t < count; ++t) {
        const Lanes f = block.force(t);
        slots[ends[t].slot] = ends[t].jEnd ? -f : f;
    }
}

// force[p] += each of p's slots, in the layout's (increasing spring) order.
void gatherParticles(const SpringLayout& layout, const Lanes* slots, std::size_t first,
                     std::size_t last, Vec3* force) {
    const std::uint32_t* offsets = layout.offsets().data();
    const std::uint32_t* entries = layout.entries().data();
    for (std::size_t p = first; p < last; ++p) {
        Lanes sum = {force[p].x(), force[p].y(), force[p].z(), Real(0)};
        for (std::uint32_t e = offsets[p]; e < offsets[p + 1]; ++e) sum += slots[entries[e]];
        force[p] = Vec3(sum[0], sum[1], sum[2]);
    }
}

}  // namespace

SpringForce::SpringForce() {
    params()
        .real("stiffness_scale", stiffnessScale_, 1.0)
        .range(0.0, 1e6)
        .group("Springs")
        .help("Factor applied to every spring's own stiffness k.");
    params()
        .real("damping_scale", dampingScale_, 1.0)
        .range(0.0, 1e6)
        .group("Springs")
        .help("Factor applied to every spring's own damping c.");
}

void SpringForce::attach(Cloth& cloth) { layout_.build(cloth, 1); }

void SpringForce::addForces(const StepContext& context, Cloth& cloth) {
    if (cloth.springs.empty()) return;
    const int parts = partCount(context.threads, cloth.particleCount(), kParticleLoopGrain);
    prepareParts(context, cloth, parts);
    // One parallel loop: each part packs its particles, computes its springs and sums its
    // particles' forces, touching no other part's data but the positions and velocities at
    // the far ends of its crossing springs; no thread waits for another in between.
    parallelFor(
        context.threads, cloth.particleCount(),
        [&](std::size_t begin, std::size_t end) {
            addPartForces(context, cloth, layout_.partStartingAt(begin), begin, end);
        },
        kParticleLoopGrain);
}

void SpringForce::prepareParts(const StepContext&, Cloth& cloth, int parts) {
    // Tearing removes springs between steps, the thread count may change, and a cloth may
    // reach addForces without an attach (a test, a tool): the check is O(1) and rebuilds
    // only for a new topology or a new number of parts.
    if (cloth.springs.empty()) return;
    layout_.update(cloth, parts);
    slots_.resize(layout_.slotCount());
    state_.resize(cloth.particleCount() + layout_.haloParticles().size());
}

void SpringForce::addPartForces(const StepContext&, Cloth& cloth, int part, std::size_t begin,
                                std::size_t end) {
    const SpringArrays& s = cloth.springs;
    if (s.empty()) return;
    const Real kScale = static_cast<Real>(stiffnessScale_);
    const Real cScale = static_cast<Real>(dampingScale_);
    ParticleState* state = state_.data();
    Lanes* slots = slots_.data();
    // The other parts' particles first: their lines come from the other cores all at once,
    // and this part reads nothing of theirs afterwards.
    const std::size_t halo = layout_.partHalo(part);
    packHalo(cloth.x.data(), cloth.v.data(), layout_.haloParticles().data() + halo,
             layout_.partHalo(part + 1) - halo, begin, state + cloth.particleCount() + halo);
    packParticles(cloth.x.data(), cloth.v.data(), begin, end, state);
    const auto& runs = layout_.runs();
    for (std::size_t r = layout_.partRun(part); r < layout_.partRun(part + 1); ++r) {
        const SpringLayout::Run run = runs[r];
        for (std::size_t first = run.begin; first < run.end; first += kBlock)
            springBlock(s, state, kScale, cScale, first,
                        std::min<std::size_t>(first + kBlock, run.end),
                        slots + run.slot + 2 * (first - run.begin));
    }
    const SpringLayout::Single* singles = layout_.singles().data();
    for (std::size_t first = layout_.partSingle(part); first < layout_.partSingle(part + 1);
         first += kBlock)
        singleBlock(s, state, kScale, cScale, singles + first,
                    std::min(kBlock, layout_.partSingle(part + 1) - first), slots);
    const std::size_t shared = layout_.partShared(part);
    reclaimShared(cloth.x.data(), cloth.v.data(), layout_.sharedParticles().data() + shared,
                  layout_.partShared(part + 1) - shared);
    const std::size_t crossing = layout_.partCrossing(part);
    for (std::size_t first = crossing; first < layout_.partCrossing(part + 1); first += kBlock)
        crossingBlock(s, state, layout_.crossings().data() + first,
                      std::min(kBlock, layout_.partCrossing(part + 1) - first), kScale, cScale,
                      slots);
    gatherParticles(layout_, slots, begin, end, cloth.force.data());
}

std::optional<double> SpringForce::potentialEnergy(const Cloth& cloth) const {
    const SpringArrays& s = cloth.springs;
    // Summed in double: cloths have many springs, each with a tiny energy.
    double energy = 0;
    for (std::size_t e = 0; e < s.size(); ++e) {
        const double length = (cloth.x[s.j[e]] - cloth.x[s.i[e]]).cast<double>().norm();
        const double stretch = length - double(s.restLength[e]);
        energy += 0.5 * stiffnessScale_ * double(s.stiffness[e]) * stretch * stretch;
    }
    return energy;
}

bool SpringForce::addJacobians(const StepContext& context, const Cloth& cloth,
                               ForceJacobian& jacobian) const {
    addSpringJacobians(cloth, stiffnessScale_, dampingScale_, context.threads, jacobian);
    return true;
}

}  // namespace weft::springs
