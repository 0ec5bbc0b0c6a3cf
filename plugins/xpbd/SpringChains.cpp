#include "SpringChains.h"

#include <weft/Parallel.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <deque>

namespace weft::xpbd {

namespace {

// A chain goes on through a particle only along a spring within about 45 degrees of its
// direction there (in the rest shape): chains follow the threads of the weave.
constexpr Real kMinAlignment = Real(0.7);

struct Chain {
    std::deque<Index> particles;
    std::deque<std::size_t> springs;
};

// Spring entries per cache line of floats: where each region's part of a group's entries starts.
constexpr std::size_t kLineEntries = 16;

// A cloth of fewer particles is one region. Splitting costs one thread about 5 % (the pile
// scene, drape-64), but in one region two threads share every chain group's particles, rows
// in one pass and columns in the next, and each pass moves half the cloth between the cores:
// on a machine that moves lines slowly the second thread then gains nothing.
constexpr std::size_t kSmallestSplitCloth = 2048;

// The first particle of region 1: where the framework's loops over particles split the cloth
// for two threads (parallelFor with kParticleLoopGrain), so that through a step each thread
// writes the same particles, whatever loop it runs. Half the cloth when the count is a
// multiple of 2048, a whole number of blocks of 1024 in each region in any case.
std::size_t boundaryOf(std::size_t n) {
    return n < kSmallestSplitCloth ? n : partRange(n, kParticleLoopGrain, 2, 0).second;
}

// A chain as it goes into a batch: which way round, and where it is split.
struct Placed {
    const Chain* chain = nullptr;
    bool reversed = false;  // taken from its back, so as to start in region 0
    std::size_t split = 0;  // its particle where the halves meet; 0: solved whole
    int region = 0;         // of a whole chain, or 0 for a split one

    std::size_t springCount() const { return chain->springs.size(); }
    Index particle(std::size_t q) const {
        return chain->particles[reversed ? chain->particles.size() - 1 - q : q];
    }
    std::size_t spring(std::size_t q) const {
        return chain->springs[reversed ? chain->springs.size() - 1 - q : q];
    }
};

// Where a chain goes: split if it crosses from one region to the other exactly once with at
// least one spring on either side of its last particle in region 0, else whole in the
// region it starts in (or, when only its first particle is in region 0, region 1).
Placed place(const Chain& chain, std::size_t boundary) {
    Placed placed{&chain};
    const auto regionOf = [&](Index p) { return std::size_t(p) >= boundary ? 1 : 0; };
    std::size_t changes = 0;
    for (std::size_t q = 1; q < chain.particles.size(); ++q)
        changes += regionOf(chain.particles[q]) != regionOf(chain.particles[q - 1]);
    placed.region = regionOf(chain.particles.front());
    if (changes != 1) return placed;
    placed.reversed = placed.region == 1;
    std::size_t inFirst = 0;  // particles in region 0, from the start
    while (regionOf(placed.particle(inFirst)) == 0) ++inFirst;
    if (inFirst >= 2) {
        placed.split = inFirst - 1;
        placed.region = 0;
    } else {
        placed.region = 1;
    }
    return placed;
}

// Springs of one kind per particle, in increasing spring order.
struct Adjacency {
    std::vector<std::size_t> offsets, entries;

    Adjacency(const SpringArrays& springs, const std::vector<std::size_t>& group,
              std::size_t particleCount)
        : offsets(particleCount + 1, 0), entries(2 * group.size()) {
        for (std::size_t s : group) {
            ++offsets[std::size_t(springs.i[s]) + 1];
            ++offsets[std::size_t(springs.j[s]) + 1];
        }
        for (std::size_t p = 0; p < particleCount; ++p) offsets[p + 1] += offsets[p];
        std::vector<std::size_t> next(offsets.begin(), offsets.end() - 1);
        for (std::size_t s : group) {
            entries[next[std::size_t(springs.i[s])]++] = s;
            entries[next[std::size_t(springs.j[s])]++] = s;
        }
    }
};

Index otherEnd(const SpringArrays& springs, std::size_t s, Index p) {
    return springs.i[s] == p ? springs.j[s] : springs.i[s];
}

// The chains of one kind: from each spring not yet taken, a path grown at both ends.
std::vector<Chain> chainGroup(const Cloth& cloth, const std::vector<std::size_t>& group) {
    const SpringArrays& springs = cloth.springs;
    const std::size_t n = cloth.particleCount();
    const Adjacency adjacency(springs, group, n);
    std::vector<char> taken(springs.size(), 0);
    std::vector<std::size_t> stamp(n, 0);  // chain number + 1 of the chain holding a particle
    std::vector<Chain> chains;

    // The untaken spring at `end` that continues the direction from `before` best, or none.
    const auto continuation = [&](Index before, Index end, std::size_t id, std::size_t& best) {
        const Vec3 incoming = cloth.restX[end] - cloth.restX[before];
        Real bestAlignment = kMinAlignment;
        bool found = false;
        for (std::size_t e = adjacency.offsets[end]; e < adjacency.offsets[end + 1]; ++e) {
            const std::size_t s = adjacency.entries[e];
            const Index next = otherEnd(springs, s, end);
            if (taken[s] || stamp[next] == id) continue;
            const Vec3 outgoing = cloth.restX[next] - cloth.restX[end];
            const Real norms = incoming.norm() * outgoing.norm();
            if (!(norms > Real(0))) continue;
            const Real alignment = incoming.dot(outgoing) / norms;
            if (alignment > bestAlignment) {
                bestAlignment = alignment;
                best = s;
                found = true;
            }
        }
        return found;
    };

    for (std::size_t first : group) {
        if (taken[first]) continue;
        const std::size_t id = chains.size() + 1;
        Chain chain;
        chain.particles = {springs.i[first], springs.j[first]};
        chain.springs = {first};
        taken[first] = 1;
        stamp[springs.i[first]] = stamp[springs.j[first]] = id;
        for (std::size_t s = 0; continuation(chain.particles[chain.particles.size() - 2],
                                             chain.particles.back(), id, s);) {
            const Index next = otherEnd(springs, s, chain.particles.back());
            chain.particles.push_back(next);
            chain.springs.push_back(s);
            taken[s] = 1;
            stamp[next] = id;
        }
        for (std::size_t s = 0; continuation(chain.particles[1], chain.particles.front(), id, s);) {
            const Index next = otherEnd(springs, s, chain.particles.front());
            chain.particles.push_front(next);
            chain.springs.push_front(s);
            taken[s] = 1;
            stamp[next] = id;
        }
        chains.push_back(std::move(chain));
    }
    return chains;
}

// Greedy colouring of chains: each takes the lowest colour that none of its particles has.
std::vector<std::size_t> colourChains(const std::vector<Chain>& chains, std::size_t n,
                                      std::size_t& colours) {
    std::vector<std::size_t> colour(chains.size(), 0);
    // Colours taken at each particle, as `words` 64-bit words; grows if a particle lies on
    // more than 64 chains' worth of colours.
    for (std::size_t words = 1;; ++words) {
        std::vector<std::uint64_t> used(n * words, 0);
        colours = 0;
        bool complete = true;
        for (std::size_t c = 0; c < chains.size() && complete; ++c) {
            std::vector<std::uint64_t> taken(words, 0);
            for (Index p : chains[c].particles)
                for (std::size_t w = 0; w < words; ++w)
                    taken[w] |= used[std::size_t(p) * words + w];
            std::size_t w = 0;
            while (w < words && taken[w] == ~std::uint64_t(0)) ++w;
            if (w == words) {
                complete = false;
                break;
            }
            const std::size_t k = 64 * w + std::size_t(std::countr_one(taken[w]));
            colour[c] = k;
            for (Index p : chains[c].particles)
                used[std::size_t(p) * words + k / 64] |= std::uint64_t(1) << (k % 64);
            colours = std::max(colours, k + 1);
        }
        if (complete) return colour;
    }
}

}  // namespace

void SpringChains::build(const Cloth& cloth) {
    groupBegin_.assign(1, 0);
    splitBegin_.clear();
    splitEnd_.clear();
    batches_.clear();
    particles_.clear();
    springs_.clear();
    chains_ = 0;
    const SpringArrays& springs = cloth.springs;
    const std::size_t boundary = boundaryOf(cloth.particleCount());
    boundary_ = boundary;
    std::vector<std::vector<Placed>> lanesOf;  // each batch's chains, lane by lane
    // Batches of kLanes chains from `placed`, in order; a split batch's lanes are padded at
    // the front so that their splits fall on one row.
    const auto addBatches = [&](const std::vector<Placed>& placed) {
        for (std::size_t first = 0; first < placed.size(); first += kLanes) {
            const std::size_t lanes = std::min(kLanes, placed.size() - first);
            Batch batch{0, particles_.size(), placed[first].split};
            for (std::size_t l = 0; l < lanes; ++l) {
                const Placed& chain = placed[first + l];
                batch.length =
                    std::max(batch.length, batch.split - chain.split + chain.springCount());
            }
            particles_.resize(particles_.size() + (batch.length + 1) * kLanes, kNone);
            for (std::size_t l = 0; l < lanes; ++l) {
                const Placed& chain = placed[first + l];
                const std::size_t offset = batch.split - chain.split;
                for (std::size_t q = 0; q <= chain.springCount(); ++q)
                    particles_[batch.particle + (offset + q) * kLanes + l] = chain.particle(q);
            }
            batches_.push_back(batch);
            lanesOf.emplace_back(placed.begin() + std::ptrdiff_t(first),
                                 placed.begin() + std::ptrdiff_t(first + lanes));
        }
    };
    // The spring entries of batches [from, to): their first halves' rows, or their second
    // halves' (a whole batch is all second half), from a cache line on.
    const auto addRows = [&](std::size_t from, std::size_t to, bool firstHalves) {
        springs_.resize((springs_.size() + kLineEntries - 1) / kLineEntries * kLineEntries, kNone);
        for (std::size_t b = from; b < to; ++b) {
            Batch& batch = batches_[b];
            const std::size_t rows = firstHalves ? batch.split : batch.length - batch.split;
            (firstHalves ? batch.slot : batch.secondSlot) = springs_.size();
            springs_.resize(springs_.size() + rows * kLanes, kNone);
            for (std::size_t l = 0; l < lanesOf[b].size(); ++l) {
                const Placed& chain = lanesOf[b][l];
                const std::size_t offset = batch.split - chain.split;
                for (std::size_t q = 0; q < chain.springCount(); ++q) {
                    const std::size_t row = offset + q;
                    if ((row < batch.split) == firstHalves)
                        springs_[batch.entry(row) + l] = std::int32_t(chain.spring(q));
                }
            }
            if (!firstHalves && batch.split == 0) batch.slot = batch.secondSlot;
        }
    };
    for (SpringKind kind : {SpringKind::Bend, SpringKind::Shear, SpringKind::Structural}) {
        std::vector<std::size_t> group;
        for (std::size_t s = 0; s < springs.size(); ++s)
            if (springs.kind[s] == kind && springs.stiffness[s] > 0) group.push_back(s);
        const std::vector<Chain> chains = chainGroup(cloth, group);
        chains_ += chains.size();
        std::size_t colours = 0;
        const std::vector<std::size_t> colour =
            colourChains(chains, cloth.particleCount(), colours);
        for (std::size_t k = 0; k < colours; ++k) {
            std::vector<Placed> whole[2], split;
            for (std::size_t c = 0; c < chains.size(); ++c) {
                if (colour[c] != k) continue;
                const Placed placed = place(chains[c], boundary);
                (placed.split > 0 ? split : whole[placed.region]).push_back(placed);
            }
            // Longest first, so that the chains of a batch have about the same length; split
            // chains by their split first, so that few lanes need padding to align it.
            const auto longer = [](const Placed& a, const Placed& b) {
                return a.springCount() > b.springCount();
            };
            std::stable_sort(whole[0].begin(), whole[0].end(), longer);
            std::stable_sort(whole[1].begin(), whole[1].end(), longer);
            std::stable_sort(split.begin(), split.end(), [](const Placed& a, const Placed& b) {
                if (a.split != b.split) return a.split > b.split;
                return a.springCount() > b.springCount();
            });
            const std::size_t begin = batches_.size();
            addBatches(whole[0]);
            splitBegin_.push_back(batches_.size());
            addBatches(split);
            splitEnd_.push_back(batches_.size());
            addBatches(whole[1]);
            groupBegin_.push_back(batches_.size());
            addRows(begin, splitBegin_.back(), false);
            addRows(splitBegin_.back(), splitEnd_.back(), true);
            addRows(splitBegin_.back(), batches_.size(), false);
        }
    }
}

}  // namespace weft::xpbd
