#pragma once
// A sweep on this machine: each run a process of its own (`weft sweep SWEEP.yaml --index K`),
// `jobs` at a time, a progress bar on a terminal, a manifest written for a run that ended
// without its own (a crash), then the summary.

#include "Arguments.h"
#include "SweepPlan.h"
#include "SweepSummary.h"

#include <filesystem>

namespace weft::cli {

// Returns the command's exit code: 0 when every run is done, 1 when one failed.
int runSweepLocally(const SweepPlan& plan, const std::filesystem::path& out, const Arguments& args,
                    int jobs);

// Prints how the runs ended (the summary's tally) and returns the exit code it makes.
int reportTally(const SweepTally& tally, const std::filesystem::path& out, long long skipped);

}  // namespace weft::cli
