#include "SpringLayout.h"

#include <weft/Parallel.h>
#include <weft/Parameter.h>

#include <algorithm>
#include <limits>
#include <string>

namespace weft::springs {

void SpringLayout::update(const Cloth& cloth, int parts) {
    if (built_ && parts_ == parts && particles_ == cloth.particleCount() &&
        springs_ == cloth.springs.size() && revision_ == cloth.springs.topologyRevision())
        return;
    build(cloth, parts);
}

int SpringLayout::partStartingAt(std::size_t firstParticle) const {
    const auto found =
        std::lower_bound(particleBegin_.begin(), particleBegin_.end() - 1, firstParticle);
    return static_cast<int>(found - particleBegin_.begin());
}

void SpringLayout::build(const Cloth& cloth, int parts) {
    const SpringArrays& springs = cloth.springs;
    const std::size_t n = cloth.particleCount();
    const std::size_t m = springs.size();
    if (m > std::size_t(std::numeric_limits<std::uint32_t>::max() / 2))
        throw ParameterError("springs", "",
                             std::to_string(m) +
                                 " springs exceed the layout's index range (at most 2^31 - 1)");
    parts = std::max(parts, 1);
    const auto partTotal = static_cast<std::size_t>(parts);
    particleBegin_.assign(partTotal + 1, n);
    for (int k = 0; k < parts; ++k)
        particleBegin_[std::size_t(k)] = partRange(n, kParticleLoopGrain, parts, k).first;
    auto partOf = [&](Index particle) {
        const auto next = std::upper_bound(particleBegin_.begin() + 1, particleBegin_.end() - 1,
                                           std::size_t(particle));
        return static_cast<std::size_t>(next - particleBegin_.begin()) - 1;
    };

    // Slots per part: two per spring inside it, one per crossing end.
    std::vector<std::size_t> slotCursor(partTotal + 1, 0);
    for (std::size_t s = 0; s < m; ++s) {
        const std::size_t a = partOf(springs.i[s]), b = partOf(springs.j[s]);
        slotCursor[a + 1] += a == b ? 2 : 1;
        if (a != b) slotCursor[b + 1] += 1;
    }
    for (std::size_t k = 0; k < partTotal; ++k) slotCursor[k + 1] += slotCursor[k];
    slotCount_ = slotCursor[partTotal];

    std::vector<std::vector<Run>> partRuns(partTotal);
    std::vector<std::vector<CrossingEnd>> partCrossings(partTotal);
    slotOfI_.resize(m);
    slotOfJ_.resize(m);
    for (std::size_t s = 0; s < m; ++s) {
        const std::size_t a = partOf(springs.i[s]), b = partOf(springs.j[s]);
        const auto spring = static_cast<std::uint32_t>(s);
        if (a == b) {
            const auto slot = static_cast<std::uint32_t>(slotCursor[a]);
            slotCursor[a] += 2;
            slotOfI_[s] = slot;
            slotOfJ_[s] = slot + 1;
            std::vector<Run>& list = partRuns[a];
            if (!list.empty() && list.back().end == spring &&
                list.back().slot + 2 * (list.back().end - list.back().begin) == slot)
                ++list.back().end;
            else
                list.push_back({spring, spring + 1, slot});
        } else {
            slotOfI_[s] = static_cast<std::uint32_t>(slotCursor[a]++);
            slotOfJ_[s] = static_cast<std::uint32_t>(slotCursor[b]++);
            partCrossings[a].push_back({spring, slotOfI_[s], 0, 0, false});
            partCrossings[b].push_back({spring, slotOfJ_[s], 0, 0, true});
        }
    }
    // Each part's halo, and its crossing ends' indices into the packed particles.
    haloParticles_.clear();
    partHalo_.assign(partTotal + 1, 0);
    auto farEnd = [&](const CrossingEnd& end) {
        return end.jEnd ? springs.i[end.spring] : springs.j[end.spring];
    };
    for (std::size_t k = 0; k < partTotal; ++k) {
        const std::size_t first = haloParticles_.size();
        for (const CrossingEnd& end : partCrossings[k]) haloParticles_.push_back(farEnd(end));
        std::sort(haloParticles_.begin() + std::ptrdiff_t(first), haloParticles_.end());
        haloParticles_.erase(std::unique(haloParticles_.begin() + std::ptrdiff_t(first),
                                         haloParticles_.end()),
                             haloParticles_.end());
        partHalo_[k + 1] = haloParticles_.size();
        for (CrossingEnd& end : partCrossings[k]) {
            const auto place = std::lower_bound(haloParticles_.begin() + std::ptrdiff_t(first),
                                                haloParticles_.end(), std::uint32_t(farEnd(end)));
            const auto packedFar =
                static_cast<std::uint32_t>(n + std::size_t(place - haloParticles_.begin()));
            end.i = end.jEnd ? packedFar : springs.i[end.spring];
            end.j = end.jEnd ? springs.j[end.spring] : packedFar;
        }
    }
    // What other parts read of each part: the halo entries, every one some part's particle.
    shared_ = haloParticles_;
    std::sort(shared_.begin(), shared_.end());
    shared_.erase(std::unique(shared_.begin(), shared_.end()), shared_.end());
    partShared_.assign(partTotal + 1, shared_.size());
    for (std::size_t k = 0; k < partTotal; ++k)
        partShared_[k] =
            std::size_t(std::lower_bound(shared_.begin(), shared_.end(), particleBegin_[k]) -
                        shared_.begin());
    runs_.clear();
    singles_.clear();
    crossings_.clear();
    partRun_.assign(partTotal + 1, 0);
    partSingle_.assign(partTotal + 1, 0);
    partCrossing_.assign(partTotal + 1, 0);
    for (std::size_t k = 0; k < partTotal; ++k) {
        for (const Run& run : partRuns[k]) {
            if (run.end - run.begin >= kShortestRun) {
                runs_.push_back(run);
                continue;
            }
            for (std::uint32_t spring = run.begin; spring < run.end; ++spring)
                singles_.push_back({spring, run.slot + 2 * (spring - run.begin)});
        }
        crossings_.insert(crossings_.end(), partCrossings[k].begin(), partCrossings[k].end());
        partRun_[k + 1] = runs_.size();
        partSingle_[k + 1] = singles_.size();
        partCrossing_[k + 1] = crossings_.size();
    }

    offsets_.assign(n + 1, 0);
    for (std::size_t s = 0; s < m; ++s) {
        ++offsets_[std::size_t(springs.i[s]) + 1];
        ++offsets_[std::size_t(springs.j[s]) + 1];
    }
    for (std::size_t p = 0; p < n; ++p) offsets_[p + 1] += offsets_[p];
    cursor_.assign(offsets_.begin(), offsets_.end() - 1);
    entries_.resize(2 * m);
    // Springs in increasing order: each particle's list comes out sorted, the i end of a
    // spring before its j end as in the serial loop.
    for (std::size_t s = 0; s < m; ++s) {
        entries_[cursor_[std::size_t(springs.i[s])]++] = slotOfI_[s];
        entries_[cursor_[std::size_t(springs.j[s])]++] = slotOfJ_[s];
    }
    built_ = true;
    parts_ = parts;
    particles_ = n;
    springs_ = m;
    revision_ = springs.topologyRevision();
}

}  // namespace weft::springs
