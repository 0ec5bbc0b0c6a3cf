#pragma once
// What `weft bench` measures for one case, and how it prints it: one `bench key=value ...`
// line per case for scripts, and a table for people.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace weft::cli {

struct BenchResult {
    std::string scene;       // "drape-64", or a scene file's stem ("sphere")
    std::string integrator;  // the preset's or the scene's integrator type
    bool drape = false;      // drape-N (compared across sizes in the table's "cost x")
    int threads = 1;
    std::size_t particles = 0;
    std::size_t springs = 0;
    long long steps = 0;
    double simulatedSeconds = 0;
    double wallSeconds = 0;  // median of the repeats
    double maxStrain = 0;    // |l - L0| / L0 over structural springs, at the end of the run
    double meanAbsStrain = 0;
    // Pairs of triangles that intersect without sharing a vertex, at the end of the run
    // (countIntersectingTrianglePairs): layers that went through each other or touch.
    std::size_t intersectingPairs = 0;
    // swing-N only: the mechanical energy kept, 1 + (E_end - E_start) / (gravity's potential
    // energy released from the start to the end). 1 keeps every joule the fall released (as
    // kinetic and elastic energy), 0 has lost them all, above 1 made energy.
    std::optional<double> energyKept;

    double msPerStep() const;
    double particleStepsPerSecond() const;
    double wallPerSimulatedSecond() const;  // wall seconds per simulated second
};

// bench scene=drape-64 integrator=xpbd threads=1 particles=4096 springs=23938 steps=1200
// sim_s=1 wall_s=0.123 ms_per_step=0.103 particle_steps_per_s=4.00e7 max_strain=0.012
// mean_abs_strain=0.002 wall_per_sim_s=0.123 intersecting_pairs=0 (one line, no newline),
// then energy_kept=0.98 for swing-N
std::string benchLine(const BenchResult& result);

// A table of every case, with each case's speed-up over the same scene and integrator on
// one thread and, for drape-N, its cost per particle-step relative to the smallest drape of
// its integrator at the same thread count.
std::string benchTable(const std::vector<BenchResult>& results);

// 4.0e7 style: `digits` decimals, no plus sign and no leading zeros in the exponent.
std::string compactScientific(double value, int digits);

}  // namespace weft::cli
