#pragma once
// `weft sweep --slurm`: the job scripts written into the output folder (SlurmScripts.h) and,
// with --submit, handed to sbatch, the summary's job depending on the array's.

#include "Arguments.h"
#include "SweepPlan.h"

#include <filesystem>

namespace weft::cli {

// Returns the command's exit code.
int writeSlurmJobs(const SweepPlan& plan, const std::filesystem::path& out, const Arguments& args);

}  // namespace weft::cli
