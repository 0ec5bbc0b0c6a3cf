#pragma once
// The Slurm job scripts of `weft sweep --slurm`: a job array with one task per run, each
// `weft sweep SWEEP.yaml --index $SLURM_ARRAY_TASK_ID`, and a job that writes the summary
// (`weft sweep --collect DIR`), to run once the array has ended.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace weft::cli {

struct SlurmOptions {
    std::filesystem::path executable;  // this weft, absolute
    std::filesystem::path sweepFile;   // absolute
    std::filesystem::path out;         // absolute
    long long runs = 0;
    std::optional<std::string> partition;
    std::optional<long long> maxParallel;  // the array's %M
    std::vector<std::string> pluginDirs;   // absolute
    bool force = false;                    // the sweep was given --force: each task needs it too
};

std::string slurmArrayScript(const SlurmOptions& options);
std::string slurmCollectScript(const SlurmOptions& options);

}  // namespace weft::cli
