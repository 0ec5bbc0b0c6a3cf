#pragma once
// One group's chains (SpringChains.h) as the pieces of a parallel sweep (weft::parallelPhases).
//
// A group takes one phase, or two when it has split batches. In its first phase a piece is a
// whole batch, solved outright, or one half of a split batch, eliminated towards the
// particle where the halves meet (ChainSolver.h); in its second phase a piece is one half
// of a split batch, substituted back and its particles moved. A phase's pieces come in the
// order of the regions: whole batches of region 0, first halves, second halves, whole batches
// of region 1; and the second phase's first halves, then second halves. Two threads that
// share the pieces in contiguous ranges, as the pool does, then each keep to one region.
//
// Every piece writes only its own chains' particles and multipliers, and the halves' shared
// values only into the batch's own Reduction, so that the pieces of a phase may run on any
// threads in any order with the same result. The two rows beside the meeting particle, which
// each half reads of the other's, are copied besides into a record per batch and half, the
// records of consecutive batches side by side: a half reads one record of the other's, from
// a run of them that the other thread wrote in order, rather than a line of each of five
// arrays.

#include "ChainSolver.h"
#include "SpringChains.h"

#include <weft/Cloth.h>

#include <cstddef>
#include <vector>

namespace weft::xpbd {

// Per entry of the chains' batches (SpringChains::springs()).
struct ChainConstants {
    const Real* compliance;
    const Real* damping;
    const Real* rest;
    Real* lambda;
};

// What a piece moves: positions, and those at the start of the substep.
struct ChainState {
    std::vector<Vec3>& x;
    const std::vector<Vec3>& previous;
    const std::vector<Real>& invMass;
};

class ChainSweep {
public:
    // Sizes the halves' shared values for these chains.
    void prepare(const SpringChains& chains);

    static std::size_t firstPhasePieces(const SpringChains& chains, std::size_t group);
    static std::size_t secondPhasePieces(const SpringChains& chains, std::size_t group);

    // Piece `piece` of group `group`'s first or second phase; the first iteration of a
    // substep clears the multipliers.
    void solveFirst(const SpringChains& chains, std::size_t group, std::size_t piece,
                    const ChainConstants& constants, Real h, bool firstIteration,
                    const ChainState& state);
    void solveSecond(const SpringChains& chains, std::size_t group, std::size_t piece,
                     const ChainConstants& constants, const ChainState& state);

private:
    // A half's row beside the meeting particle, its Reduction's values at that row.
    struct MeetingRow {
        alignas(16) Real direction[3][SpringChains::kLanes];
        Real coefficient[SpringChains::kLanes];
        Real rhs[SpringChains::kLanes];
    };

    // The Reduction of a batch's spring entries from `slot` on.
    ChainSolver::Reduction reductionAt(std::size_t slot);
    static ChainSolver::Reduction reductionOf(MeetingRow& row);
    // Copies row `entry` of the Reductions into `row`.
    void keep(std::size_t entry, MeetingRow& row) const;

    std::vector<Real> direction_[3], coefficient_, rhs_;
    // Per batch: the first half's last row, the second half's first.
    std::vector<MeetingRow> before_, after_;
};

}  // namespace weft::xpbd
