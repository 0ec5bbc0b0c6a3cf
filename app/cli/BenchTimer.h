#pragma once
// Timing one bench case, whatever its scene: an untimed warm-up, then `repeat` runs from the
// initial state, each of the steps that fill the simulated seconds; the median wall time, and
// what the cloth looks like at the end of the last run.

#include "BenchReport.h"
#include "ProgressBar.h"

#include <weft/Simulation.h>

#include <string>

namespace weft::cli {

struct CaseRun {
    BenchResult result;
    bool ok = false;
    std::string failure;  // the SimulationError's message when the state turned non-finite
};

class BenchTimer {
public:
    // `total` cases in all, for the progress bar (drawn unless quiet, on a terminal only).
    BenchTimer(int repeat, int total, bool quiet)
        : repeat_(repeat), total_(total), progress_(!quiet) {}

    // Runs one case on `threads` threads for ceil(seconds / dt) steps. `identity` gives the
    // scene's and integrator's names and whether it is drape-N; the rest is measured, and the
    // energy kept (BenchResult::energyKept) when `energy` is set (swing-N).
    CaseRun run(Simulation& simulation, const BenchResult& identity, int threads, double seconds,
                bool energy = false);

    // Clears the progress bar (before printing a case's line).
    void finish() { progress_.finish(); }

private:
    int repeat_;
    int total_;
    int done_ = 0;
    ProgressBar progress_;
};

}  // namespace weft::cli
