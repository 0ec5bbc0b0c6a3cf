#pragma once
// The cloth's springs cut into chains, sorted into groups of chains that share no particle,
// and packed side by side in batches of kLanes chains.
//
// A chain is a path of springs of one kind, p0 - p1 - ... - pm, that goes on as straight as
// the rest shape allows: on a grid, the structural springs give one chain per row and one
// per column, the shear springs one per diagonal, the bending springs two per row and two
// per column. The solver satisfies the constraints of a whole chain at once (one
// tridiagonal system), so that a tension travels the length of a row within one iteration
// instead of one spring per iteration.
//
// The chains of one group are disjoint, so a group's chains can be solved in any order, by
// any number of threads, with the same result; solving group after group is a block
// Gauss-Seidel sweep whose outcome does not depend on the thread count. A batch holds
// kLanes chains of one group, longest first, so that their systems are solved together,
// lane by lane: the solver's long chains of dependent divisions then overlap.
//
// The particles are cut into two regions, the lower and the upper part of their indices (on
// a grid, the top and bottom halves of the rows), by a rule of the particle count alone:
// where the framework's loops over particles split them for two threads. A
// chain that goes from one region to the other once is oriented to start in region 0 and is
// split where it leaves it: its two halves are eliminated from their outer ends towards the
// particle where they meet (ChainSolver.h), so that each half reads and writes the particles
// of one region only. Two threads that take a region each then keep their particles in their
// own caches through the whole sweep, rows, columns and diagonals alike, instead of handing
// half of the cloth's positions to each other at every change of group. A group's batches
// come in that order: whole chains of region 0, split chains, whole chains of region 1.

#include <weft/Cloth.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace weft::xpbd {

class SpringChains {
public:
    static constexpr std::size_t kLanes = 4;
    // A padding entry of a batch: no particle, no spring.
    static constexpr std::int32_t kNone = -1;

    // Chains the springs of positive stiffness, kind by kind in the order bend, shear,
    // structural (their groups in that order: a sweep leaves its last groups the most
    // exactly satisfied, and stretch along the weave is the one that shows).
    void build(const Cloth& cloth);

    std::size_t groupCount() const { return groupBegin_.size() - 1; }
    // Group g is batches groupBegin(g) .. groupBegin(g + 1) - 1, of which the split ones are
    // splitBegin(g) .. splitEnd(g) - 1 (whole chains of region 0 before, of region 1 after).
    std::size_t groupBegin(std::size_t g) const { return groupBegin_[g]; }
    std::size_t splitBegin(std::size_t g) const { return splitBegin_[g]; }
    std::size_t splitEnd(std::size_t g) const { return splitEnd_[g]; }
    std::size_t batchCount() const { return batches_.size(); }
    // The first particle of region 1 (the particle count when the cloth is one region).
    std::size_t regionBoundary() const { return boundary_; }
    std::size_t chainCount() const { return chains_; }

    struct Batch {
        std::size_t length;    // rows: springs of its longest lane
        std::size_t particle;  // its first entry in particles()
        // For a split batch, the row of the particle where the halves meet, the same in every
        // lane (lanes are padded at the front to align it): rows 0 .. split - 1 are the first
        // half, split .. length - 1 the second. 0 for a batch solved whole.
        std::size_t split = 0;
        // The entries in springs() of rows 0 .. split - 1 from `slot` on, of the others from
        // `secondSlot` on: the halves' rows lie apart (see springs()).
        std::size_t slot = 0, secondSlot = 0;

        std::size_t entry(std::size_t row) const {
            return row < split ? slot + row * kLanes : secondSlot + (row - split) * kLanes;
        }
    };
    const Batch& batch(std::size_t b) const { return batches_[b]; }
    // Particle k of lane l of batch b is particles()[batch(b).particle + k * kLanes + l],
    // k = 0 .. length; spring k of the lane, between its particles k and k + 1, is
    // springs()[batch(b).entry(k) + l], k = 0 .. length - 1. Lanes of shorter chains are
    // padded with kNone (at the end, and for split batches at the front too). The spring
    // entries of a group lie region by region, each part starting on a cache line: whole
    // batches of region 0, first halves, second halves, whole batches of region 1, so that
    // two threads solving a region each write no cache line of the other's (multipliers,
    // the halves' shared values).
    const std::vector<std::int32_t>& particles() const { return particles_; }
    const std::vector<std::int32_t>& springs() const { return springs_; }

private:
    std::vector<std::size_t> groupBegin_{0}, splitBegin_, splitEnd_;
    std::vector<Batch> batches_;
    std::vector<std::int32_t> particles_;
    std::vector<std::int32_t> springs_;
    std::size_t chains_ = 0;
    std::size_t boundary_ = 0;
};

}  // namespace weft::xpbd
