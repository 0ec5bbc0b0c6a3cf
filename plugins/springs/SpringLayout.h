#pragma once
// How the spring force lays its work out over the step's threads, so that each thread works
// on its own particles from start to end of an evaluation, without waiting for another, and
// the results never depend on the thread count.
//
// The particles are cut into parts as parallelFor cuts them with kParticleLoopGrain, the
// same parts the integrators and the framework use. Every spring end has a slot holding the
// spring's force on that end (f on i, -f on j), and each part writes the slots of its own
// particles' ends:
// - a spring with both ends in one part is computed by that part, with its two slots side
//   by side, f then -f: in runs of consecutive springs, or one by one where runs would be
//   short (beside a part boundary, where inner and crossing springs alternate);
// - a spring across two parts is computed by both, each writing only its own end's slot
//   (the same inputs and operations give the same bits), the other end read from the part's
//   halo: a copy of the other parts' particles that its springs reach.
// Then each particle adds its slots. A particle's entries name them in increasing spring
// order, so that adding them one after the other repeats, per particle, exactly the
// additions of a serial loop over the springs: the forces are the serial loop's bit for
// bit, whatever the number of threads. Slots are grouped by part, so no two threads write
// the same cache line except at the edges of their groups.

#include <weft/Cloth.h>

#include <cstdint>
#include <vector>

namespace weft::springs {

class SpringLayout {
public:
    // Rebuilds the layout unless it was built for this particle count, this spring topology
    // (SpringArrays::topologyRevision) and this number of parts, an O(1) check.
    void update(const Cloth& cloth, int parts);
    // Rebuilds unconditionally: counting sorts over the springs and their ends,
    // O(particles + springs).
    void build(const Cloth& cloth, int parts);

    // Consecutive springs [begin, end) with both ends in one part; spring begin + t has its
    // slots at slot + 2 t (i end) and slot + 2 t + 1 (j end).
    struct Run {
        std::uint32_t begin, end, slot;
    };
    // A spring inside a part, outside the runs; its slots are slot and slot + 1.
    struct Single {
        std::uint32_t spring, slot;
    };
    // One end of a spring across parts, computed by the part that owns this end. i and j
    // are the spring's ends as indices into the packed particles: the own end's particle
    // index, the other end's place in this part's halo.
    struct CrossingEnd {
        std::uint32_t spring, slot, i, j;
        bool jEnd;  // the particle is the spring's j end: its slot holds -f
    };

    int parts() const { return parts_; }
    std::size_t slotCount() const { return slotCount_; }
    // The part whose particles start at `firstParticle` (a part boundary).
    int partStartingAt(std::size_t firstParticle) const;
    // Runs shorter than this are computed spring by spring.
    static constexpr std::uint32_t kShortestRun = 16;
    // Part k's runs are runs()[partRun(k)] up to runs()[partRun(k + 1)], its crossing ends
    // crossings()[partCrossing(k)] up to crossings()[partCrossing(k + 1)]; both in
    // increasing spring order.
    const std::vector<Run>& runs() const { return runs_; }
    std::size_t partRun(int part) const { return partRun_[std::size_t(part)]; }
    // Part k's other inner springs: singles()[partSingle(k)] up to singles()[partSingle(k + 1)].
    const std::vector<Single>& singles() const { return singles_; }
    std::size_t partSingle(int part) const { return partSingle_[std::size_t(part)]; }
    const std::vector<CrossingEnd>& crossings() const { return crossings_; }
    std::size_t partCrossing(int part) const { return partCrossing_[std::size_t(part)]; }
    // Part k's halo: the other parts' particles at the far ends of its crossing springs, in
    // increasing order, haloParticles()[partHalo(k)] up to haloParticles()[partHalo(k + 1)].
    // The part packs them itself, from the cloth, at the start of its evaluation, after the
    // cloth's own packed particles: halo entry h at packed index particles + h. Its crossing
    // springs then read another core's lines once, together, and no other part's records.
    const std::vector<std::uint32_t>& haloParticles() const { return haloParticles_; }
    std::size_t partHalo(int part) const { return partHalo_[std::size_t(part)]; }
    // Part k's particles in other parts' halos, in increasing order: sharedParticles()
    // [partShared(k)] up to sharedParticles()[partShared(k + 1)].
    const std::vector<std::uint32_t>& sharedParticles() const { return shared_; }
    std::size_t partShared(int part) const { return partShared_[std::size_t(part)]; }
    // Particle p's slots, in increasing spring order, are entries()[offsets()[p]] up to
    // entries()[offsets()[p + 1]].
    const std::vector<std::uint32_t>& offsets() const { return offsets_; }
    const std::vector<std::uint32_t>& entries() const { return entries_; }

private:
    std::vector<std::size_t> particleBegin_;  // parts + 1
    std::vector<Run> runs_;
    std::vector<std::size_t> partRun_;  // parts + 1
    std::vector<Single> singles_;
    std::vector<std::size_t> partSingle_;  // parts + 1
    std::vector<CrossingEnd> crossings_;
    std::vector<std::size_t> partCrossing_;  // parts + 1
    std::vector<std::uint32_t> haloParticles_;
    std::vector<std::size_t> partHalo_;  // parts + 1
    std::vector<std::uint32_t> shared_;
    std::vector<std::size_t> partShared_;           // parts + 1
    std::vector<std::uint32_t> slotOfI_, slotOfJ_;  // scratch
    std::vector<std::uint32_t> offsets_;
    std::vector<std::uint32_t> entries_;
    std::vector<std::uint32_t> cursor_;  // scratch
    std::size_t slotCount_ = 0;
    bool built_ = false;
    int parts_ = 0;
    std::size_t particles_ = 0;
    std::size_t springs_ = 0;
    std::uint64_t revision_ = 0;
};

}  // namespace weft::springs
