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
// threads in any order with the same result.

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
    // The Reduction of a batch's spring entries from `slot` on.
    ChainSolver::Reduction reductionAt(std::size_t slot);

    std::vector<Real> direction_[3], coefficient_, rhs_;
};

}  // namespace weft::xpbd
