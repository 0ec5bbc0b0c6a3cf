// The chains of xpbd split in two regions (SpringChains.h, ChainSolver.h), compiled into the
// test: a batch solved in two halves meeting at a particle moves every particle and updates
// every multiplier as the whole batch's solve does, to rounding, wherever the split falls and
// with padded lanes; on a 96 x 96 grid every spring is in one chain, once, and each half of a
// split batch keeps to the particles of its region (the meeting particle being region 0's),
// as do whole chains (but for the first particle of one that only starts in region 0).

#include "ChainSolver.h"
#include "SpringChains.h"

#include "GridCloth.h"

#include <weft/Parallel.h>

#include <QtTest>
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

using namespace weft;
using namespace weft::xpbd;

namespace {

constexpr std::size_t L = ChainSolver::L;

// A batch of L lanes of `rows` springs: lane l starts `padding[l]` rows in (its earlier rows
// are padding), lane 3 is all padding, particle 0 of lane 1 is pinned.
struct Batch {
    std::size_t rows;
    std::vector<Real> position[3], motion[3], inverseMass;
    std::vector<Real> compliance, damping, rest, lambda;

    Batch(std::size_t m, unsigned seed) : rows(m) {
        std::minstd_rand random(seed);
        const auto uniform = [&](double a, double b) {
            return Real(a + (b - a) * double(random() % 100000) / 100000.0);
        };
        const std::size_t padding[L] = {0, 2, 5, m + 1};
        for (auto* a : {&position[0], &position[1], &position[2], &motion[0], &motion[1],
                        &motion[2], &inverseMass})
            a->assign((m + 1) * L, 0);
        for (auto* a : {&compliance, &damping, &rest, &lambda}) a->assign(m * L, 0);
        for (std::size_t l = 0; l < L; ++l)
            for (std::size_t k = 0; k <= m; ++k) {
                const std::size_t e = k * L + l;
                if (k < padding[l]) continue;
                // Along x, stretched or compressed by a few percent, wavy in y and z.
                position[0][e] = Real(0.1) * Real(k) * uniform(0.97, 1.04);
                position[1][e] = uniform(-0.01, 0.01);
                position[2][e] = uniform(-0.01, 0.01);
                for (int a = 0; a < 3; ++a) motion[a][e] = uniform(-0.003, 0.003);
                inverseMass[e] = (l == 1 && k == padding[l]) ? Real(0) : uniform(5, 20);
                if (k == m) continue;
                compliance[e] = uniform(1e-6, 1e-3);
                damping[e] = uniform(0, 0.5);
                rest[e] = Real(0.1);
            }
        // Spring rows of padding lanes have no constraint.
        for (std::size_t l = 0; l < L; ++l)
            for (std::size_t k = 0; k < std::min(padding[l], m); ++k)
                compliance[k * L + l] = std::numeric_limits<Real>::infinity();
    }

    // Fills the solver's particle rows from row `first` on (rows + 1 of them).
    void fill(ChainSolver& solver, std::size_t first, std::size_t count, bool positions) const {
        for (std::size_t e = 0; e < (count + 1) * L; ++e) {
            solver.inverseMass()[e] = inverseMass[first * L + e];
            if (!positions) continue;
            for (int a = 0; a < 3; ++a) {
                solver.position(a)[e] = position[a][first * L + e];
                solver.motion(a)[e] = motion[a][first * L + e];
            }
        }
    }
};

}  // namespace

class TestChainHalves : public QObject {
    Q_OBJECT
private slots:
    void halvesSolveTheWholeChain() {
        const Real h = Real(1.0 / 600.0);
        const std::size_t m = 37;
        for (std::size_t split : {1u, 6u, 18u, 36u}) {
            const Batch batch(m, unsigned(split));
            ChainSolver solver;
            // The whole batch.
            std::vector<Real> wholeLambda = batch.lambda;
            solver.begin(m);
            batch.fill(solver, 0, m, true);
            solver.solve(batch.compliance.data(), batch.damping.data(), batch.rest.data(),
                         wholeLambda.data(), h);
            std::vector<Real> whole[3];
            for (int a = 0; a < 3; ++a)
                whole[a].assign(solver.motion(a), solver.motion(a) + (m + 1) * L);

            // Its two halves, meeting at particle row `split`.
            std::vector<Real> direction[3], coefficient(m * L), rhs(m * L);
            for (auto& d : direction) d.assign(m * L, 0);
            const auto at = [&](std::size_t row) {
                const std::size_t e = row * L;
                return ChainSolver::Reduction{{direction[0].data() + e, direction[1].data() + e,
                                               direction[2].data() + e},
                                              coefficient.data() + e,
                                              rhs.data() + e};
            };
            std::vector<Real> halfLambda = batch.lambda;
            const std::size_t e = split * L;
            solver.begin(split);
            batch.fill(solver, 0, split, true);
            solver.eliminateFirst(batch.compliance.data(), batch.damping.data(), batch.rest.data(),
                                  halfLambda.data(), h, at(0));
            solver.begin(m - split);
            batch.fill(solver, split, m - split, true);
            solver.eliminateSecond(batch.compliance.data() + e, batch.damping.data() + e,
                                   batch.rest.data() + e, halfLambda.data() + e, h, at(split));
            std::vector<Real> halves[3];
            for (auto& a : halves) a.assign((m + 1) * L, 0);
            solver.begin(split);
            batch.fill(solver, 0, split, false);
            solver.substituteFirst(at(0), at(split), halfLambda.data());
            for (int a = 0; a < 3; ++a)
                std::copy(solver.motion(a), solver.motion(a) + (split + 1) * L, halves[a].begin());
            solver.begin(m - split);
            batch.fill(solver, split, m - split, false);
            solver.substituteSecond(at(split - 1), at(split), halfLambda.data() + e);
            for (int a = 0; a < 3; ++a)
                std::copy(solver.motion(a) + L, solver.motion(a) + (m - split + 1) * L,
                          halves[a].begin() + std::ptrdiff_t(e + L));

            double largest = 0, worst = 0;
            for (int a = 0; a < 3; ++a)
                for (std::size_t k = 0; k < whole[a].size(); ++k) {
                    largest = std::max(largest, std::abs(double(whole[a][k])));
                    worst = std::max(worst, std::abs(double(whole[a][k] - halves[a][k])));
                }
            const QString what = QString("split %1: largest displacement %2, worst difference %3")
                                     .arg(split)
                                     .arg(largest)
                                     .arg(worst);
            QVERIFY2(largest > 1e-4, qPrintable(what));
            QVERIFY2(worst <= 1e-4 * largest, qPrintable(what));
            double lambdaLargest = 0, lambdaWorst = 0;
            for (std::size_t k = 0; k < m * L; ++k) {
                lambdaLargest = std::max(lambdaLargest, std::abs(double(wholeLambda[k])));
                lambdaWorst =
                    std::max(lambdaWorst, std::abs(double(wholeLambda[k] - halfLambda[k])));
            }
            QVERIFY2(lambdaWorst <= 1e-4 * lambdaLargest, qPrintable(what));
            // Padding and pinned particles stay where they are.
            for (int a = 0; a < 3; ++a) {
                QCOMPARE(halves[a][1], Real(0));          // lane 1, row 0: padding
                QCOMPARE(halves[a][3], Real(0));          // lane 3: all padding
                QCOMPARE(halves[a][2 * L + 1], Real(0));  // lane 1's pinned first particle
            }
        }
    }

    void splitBatchesKeepToTheirRegions() {
        GridSpec grid;
        grid.rows = grid.cols = 96;  // 9216 particles: large enough to be split in two regions
        Cloth cloth = test::gridCloth(grid);
        SpringChains chains;
        chains.build(cloth);
        const std::size_t boundary = chains.regionBoundary();
        // Where the framework's loops over particles split them for two threads.
        QCOMPARE(boundary, partRange(cloth.particleCount(), kParticleLoopGrain, 2, 0).second);
        std::vector<int> uses(cloth.springs.size(), 0);
        for (std::int32_t s : chains.springs())
            if (s != SpringChains::kNone) ++uses[std::size_t(s)];
        QVERIFY(std::all_of(uses.begin(), uses.end(), [](int u) { return u == 1; }));
        std::size_t splitBatches = 0;
        for (std::size_t g = 0; g < chains.groupCount(); ++g) {
            QVERIFY(chains.groupBegin(g) <= chains.splitBegin(g));
            QVERIFY(chains.splitBegin(g) <= chains.splitEnd(g));
            QVERIFY(chains.splitEnd(g) <= chains.groupBegin(g + 1));
            for (std::size_t b = chains.groupBegin(g); b < chains.groupBegin(g + 1); ++b) {
                const SpringChains::Batch& batch = chains.batch(b);
                const bool split = b >= chains.splitBegin(g) && b < chains.splitEnd(g);
                QCOMPARE(batch.split > 0, split);
                splitBatches += split;
                // Region 0's whole batches, then the split ones, then region 1's.
                const int region = b < chains.splitBegin(g) ? 0 : 1;
                for (std::size_t l = 0; l < L; ++l) {
                    bool first = true;
                    for (std::size_t k = 0; k <= batch.length; ++k) {
                        const std::int32_t p = chains.particles()[batch.particle + k * L + l];
                        if (p == SpringChains::kNone) continue;
                        const int in = std::size_t(p) >= boundary ? 1 : 0;
                        if (split)
                            QCOMPARE(in, k <= batch.split ? 0 : 1);
                        else if (!first)
                            QCOMPARE(in, region);
                        first = false;
                    }
                }
            }
        }
        // Every column and diagonal crosses between the two halves of the rows.
        QVERIFY(splitBatches > 0);
        // A cloth of fewer than 2048 particles is one region (its sweep is too short to gain):
        // the default curtain's 32 x 32.
        GridSpec small = grid;
        small.rows = small.cols = 32;
        Cloth curtain = test::gridCloth(small);
        chains.build(curtain);
        QCOMPARE(chains.regionBoundary(), curtain.particleCount());
        for (std::size_t g = 0; g < chains.groupCount(); ++g)
            QCOMPARE(chains.splitBegin(g), chains.splitEnd(g));
    }
};

QTEST_GUILESS_MAIN(TestChainHalves)
#include "test_chain_halves.moc"
