#pragma once
// One run of a sweep, in a process of its own (`weft sweep SWEEP.yaml --index K`, which the
// local sweep starts for each run and a Slurm array task runs): the resolved scene, the
// simulation, what the sweep keeps, then manifest.json, written last and atomically, so that a
// run that has one has finished.

#include "RunManifest.h"
#include "SweepPlan.h"

#include <weft/Registry.h>
#include <weft/Scene.h>

#include <filesystem>

namespace weft::cli {

// Runs `index` of the plan into out/run_NNNNN; `scene` is the base scene, which the run's
// parameters change. Returns the run's exit code (as `weft run`'s).
int runSweepIndex(const SweepPlan& plan, Scene& scene, const Registry& registry,
                  const std::filesystem::path& out, long long index);

// The manifest of a run that ended without writing its own (a crash): failed, with why.
RunManifest manifestOfLostRun(const SweepPlan& plan, long long index, const std::string& why);

// A path as the manifest names it: relative to the sweep file's folder (absolute only on
// another root), so that the same sweep gives the same manifests wherever it is run from.
std::string manifestPath(const SweepPlan& plan, const std::filesystem::path& file);

}  // namespace weft::cli
