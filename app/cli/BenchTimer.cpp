#include "BenchTimer.h"

#include <weft/FrameStats.h>
#include <weft/Stats.h>
#include <weft/TriangleIntersections.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

namespace weft::cli {

namespace {

// Kinetic energy plus every force's potential energy (springs, gravity), J.
double mechanicalEnergy(const Simulation& simulation) {
    return measure(simulation.cloth()).kineticEnergy + potentialEnergy(simulation);
}

// The work of the cloth's uniform acceleration (gravity) on its free particles from `start` to
// where they are now: the potential energy the fall released, J.
double releasedByFall(const Cloth& cloth, const std::vector<Vec3>& start) {
    const Vec3d g = cloth.acceleration.cast<double>();
    double released = 0;
    for (std::size_t p = 0; p < cloth.particleCount(); ++p)
        if (cloth.invMass[p] > 0)
            released += double(cloth.mass[p]) * g.dot((cloth.x[p] - start[p]).cast<double>());
    return released;
}

}  // namespace

CaseRun BenchTimer::run(Simulation& simulation, const BenchResult& identity, int threads,
                        double seconds, bool energy) {
    CaseRun run;
    BenchResult& r = run.result;
    r = identity;
    r.threads = threads;
    r.particles = simulation.cloth().particleCount();
    r.springs = simulation.cloth().springs.size();
    const double dt = simulation.timeStep();
    r.steps = std::max(1LL, static_cast<long long>(std::ceil(seconds / dt - 1e-9)));
    r.simulatedSeconds = double(r.steps) * dt;
    simulation.setThreads(threads);

    const std::string label = r.scene + " " + r.integrator + " threads=" + std::to_string(threads);
    const int done = done_++;
    // Untimed warm-up: the caches, the first allocations and the worker threads.
    const long long warmUp = std::min(r.steps, std::max(10LL, r.steps / 10));
    std::vector<double> walls;
    double startEnergy = 0;
    std::vector<Vec3> startPositions;
    try {
        for (long long s = 0; s < warmUp; ++s) simulation.step();
        for (int repeat = 0; repeat < repeat_; ++repeat) {
            simulation.reset();
            // Untimed: the state the energy kept is measured from, in the last run.
            if (energy && repeat + 1 == repeat_) {
                startEnergy = mechanicalEnergy(simulation);
                startPositions = simulation.cloth().x;
            }
            const auto start = std::chrono::steady_clock::now();
            for (long long s = 1; s <= r.steps; ++s) {
                simulation.step();
                // Every 256 steps, and every step of a scene whose steps are slow.
                if ((s & 255) == 0 || r.steps < 4096) {
                    const double fraction =
                        (double(done) + (double(repeat) + double(s) / double(r.steps)) / repeat_) /
                        double(total_);
                    progress_.update(fraction, label + ", repeat " + std::to_string(repeat + 1) +
                                                   "/" + std::to_string(repeat_));
                }
            }
            walls.push_back(
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        }
    } catch (const SimulationError& e) {
        run.failure = e.what();
        return run;
    }
    std::sort(walls.begin(), walls.end());
    const std::size_t mid = walls.size() / 2;
    r.wallSeconds = walls.size() % 2 ? walls[mid] : 0.5 * (walls[mid - 1] + walls[mid]);
    const ClothStats stats = measure(simulation.cloth());
    r.maxStrain = stats.maxStrain;
    r.meanAbsStrain = stats.meanAbsStrain;
    r.intersectingPairs = countIntersectingTrianglePairs(simulation.cloth());
    if (energy) {
        const double released = releasedByFall(simulation.cloth(), startPositions);
        if (released > 0)
            r.energyKept = 1 + (mechanicalEnergy(simulation) - startEnergy) / released;
    }
    run.ok = true;
    return run;
}

}  // namespace weft::cli
