#include "ChainSweep.h"

#include <algorithm>

namespace weft::xpbd {

namespace {

constexpr std::size_t L = SpringChains::kLanes;

// One solver per thread, kept: its arrays are sized once.
ChainSolver& threadSolver() {
    thread_local ChainSolver solver;
    return solver;
}

// Which way gather and scatter go through a batch's rows. A first half's go from its meeting
// particle towards its far end (Backwards): on a grid its rows run down a column, a stride the
// hardware prefetcher follows, and it follows a little past where the loop stops. Run towards
// the region boundary, it would fetch, at every batch, a few rows of the other region's
// particles into this core, which the other thread then writes and must take back; run away
// from it, it fetches nothing that the other thread uses. Either way, the same values.
enum class Direction { Forwards, Backwards };

// Particle rows [first, first + rows] of the batch into the solver's rows 0 .. rows; with
// `Positions`, their positions and motions too, else their inverse masses only.
template <bool Positions>
void gather(ChainSolver& solver, const std::int32_t* p, std::size_t first, std::size_t rows,
            const ChainState& state, Direction direction = Direction::Forwards) {
    Real* inverseMass = solver.inverseMass();
    Real* position[3] = {solver.position(0), solver.position(1), solver.position(2)};
    Real* motion[3] = {solver.motion(0), solver.motion(1), solver.motion(2)};
    const Vec3* x = state.x.data();
    const Vec3* previous = state.previous.data();
    const Real* w = state.invMass.data();
    p += first * L;
    const std::size_t entries = (rows + 1) * L;
    for (std::size_t k = 0; k < entries; ++k) {
        const std::size_t e = direction == Direction::Forwards ? k : entries - 1 - k;
        const std::int32_t q = p[e];
        if (q == SpringChains::kNone) {
            inverseMass[e] = 0;
            if constexpr (Positions)
                for (int a = 0; a < 3; ++a) position[a][e] = motion[a][e] = 0;
            continue;
        }
        inverseMass[e] = w[q];
        if constexpr (Positions) {
            for (int a = 0; a < 3; ++a) {
                position[a][e] = x[q][a];
                motion[a][e] = x[q][a] - previous[q][a];
            }
        }
    }
}

// Adds the displacements of the solver's rows [begin, end] to the particles of batch rows
// first + begin .. first + end.
void scatter(ChainSolver& solver, const std::int32_t* p, std::size_t first, std::size_t begin,
             std::size_t end, const ChainState& state, Direction direction = Direction::Forwards) {
    const Real* inverseMass = solver.inverseMass();
    const Real* motion[3] = {solver.motion(0), solver.motion(1), solver.motion(2)};
    Vec3* x = state.x.data();
    p += first * L;
    const std::size_t from = begin * L, to = (end + 1) * L;
    for (std::size_t k = from; k < to; ++k) {
        const std::size_t e = direction == Direction::Forwards ? k : from + to - 1 - k;
        const std::int32_t q = p[e];
        if (q != SpringChains::kNone && inverseMass[e] != 0)
            x[q] += Vec3(motion[0][e], motion[1][e], motion[2][e]);
    }
}

ChainConstants offset(const ChainConstants& c, std::size_t by) {
    return {c.compliance + by, c.damping + by, c.rest + by, c.lambda + by};
}

}  // namespace

void ChainSweep::prepare(const SpringChains& chains) {
    const std::size_t entries = chains.springs().size();
    for (std::vector<Real>& a : direction_) a.resize(entries);
    coefficient_.resize(entries);
    rhs_.resize(entries);
    before_.resize(chains.batchCount());
    after_.resize(chains.batchCount());
}

ChainSolver::Reduction ChainSweep::reductionOf(MeetingRow& row) {
    return {{row.direction[0], row.direction[1], row.direction[2]}, row.coefficient, row.rhs};
}

void ChainSweep::keep(std::size_t entry, MeetingRow& row) const {
    for (std::size_t l = 0; l < L; ++l) {
        for (int a = 0; a < 3; ++a) row.direction[a][l] = direction_[a][entry + l];
        row.coefficient[l] = coefficient_[entry + l];
        row.rhs[l] = rhs_[entry + l];
    }
}

ChainSolver::Reduction ChainSweep::reductionAt(std::size_t slot) {
    return {{direction_[0].data() + slot, direction_[1].data() + slot, direction_[2].data() + slot},
            coefficient_.data() + slot,
            rhs_.data() + slot};
}

std::size_t ChainSweep::firstPhasePieces(const SpringChains& chains, std::size_t group) {
    const std::size_t split = chains.splitEnd(group) - chains.splitBegin(group);
    return chains.groupBegin(group + 1) - chains.groupBegin(group) + split;
}

std::size_t ChainSweep::secondPhasePieces(const SpringChains& chains, std::size_t group) {
    return 2 * (chains.splitEnd(group) - chains.splitBegin(group));
}

void ChainSweep::solveFirst(const SpringChains& chains, std::size_t group, std::size_t piece,
                            const ChainConstants& constants, Real h, bool firstIteration,
                            const ChainState& state) {
    const std::size_t before = chains.splitBegin(group) - chains.groupBegin(group);
    const std::size_t split = chains.splitEnd(group) - chains.splitBegin(group);
    // Whole batches of region 0, first halves, second halves, whole batches of region 1.
    const bool whole = piece < before || piece >= before + 2 * split;
    const bool second = !whole && piece >= before + split;
    const std::size_t b = whole
                              ? chains.groupBegin(group) + (piece < before ? piece : piece - split)
                              : chains.splitBegin(group) + (piece - before) % split;
    const SpringChains::Batch& batch = chains.batch(b);
    const std::int32_t* p = &chains.particles()[batch.particle];
    // The rows this piece solves.
    const std::size_t first = second ? batch.split : 0;
    const std::size_t rows = whole    ? batch.length
                             : second ? batch.length - batch.split
                                      : batch.split;
    const ChainConstants at = offset(constants, batch.entry(first));
    // The multipliers start each substep at zero, cleared by the thread that uses them.
    if (firstIteration) std::fill_n(at.lambda, rows * L, Real(0));
    ChainSolver& solver = threadSolver();
    solver.begin(rows);
    const bool firstHalf = !whole && !second;
    gather<true>(solver, p, first, rows, state,
                 firstHalf ? Direction::Backwards : Direction::Forwards);
    if (whole) {
        solver.solve(at.compliance, at.damping, at.rest, at.lambda, h);
        scatter(solver, p, 0, 0, rows, state);
    } else if (!second) {
        solver.eliminateFirst(at.compliance, at.damping, at.rest, at.lambda, h,
                              reductionAt(batch.slot));
        keep(batch.entry(batch.split - 1), before_[b]);
    } else {
        solver.eliminateSecond(at.compliance, at.damping, at.rest, at.lambda, h,
                               reductionAt(batch.entry(batch.split)));
        keep(batch.entry(batch.split), after_[b]);
    }
}

void ChainSweep::solveSecond(const SpringChains& chains, std::size_t group, std::size_t piece,
                             const ChainConstants& constants, const ChainState& state) {
    const std::size_t split = chains.splitEnd(group) - chains.splitBegin(group);
    const bool second = piece >= split;
    const std::size_t b = chains.splitBegin(group) + piece % split;
    const SpringChains::Batch& batch = chains.batch(b);
    const std::int32_t* p = &chains.particles()[batch.particle];
    const std::size_t meeting = batch.split;
    ChainSolver& solver = threadSolver();
    // Each half reads the other's row beside the meeting particle from its record, and its
    // own rows where it wrote them: both meet on the same values.
    if (!second) {
        solver.begin(meeting);
        gather<false>(solver, p, 0, meeting, state, Direction::Backwards);
        solver.substituteFirst(reductionAt(batch.slot), reductionOf(after_[b]),
                               constants.lambda + batch.slot);
        scatter(solver, p, 0, 0, meeting, state, Direction::Backwards);
    } else {
        const std::size_t rows = batch.length - meeting;
        solver.begin(rows);
        gather<false>(solver, p, meeting, rows, state);
        solver.substituteSecond(reductionOf(before_[b]), reductionAt(batch.entry(meeting)),
                                constants.lambda + batch.entry(meeting));
        // Its row 0 is the meeting particle, which the first half moves.
        scatter(solver, p, meeting, 1, rows, state);
    }
}

}  // namespace weft::xpbd
