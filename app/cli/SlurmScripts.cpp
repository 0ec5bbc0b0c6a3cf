#include "SlurmScripts.h"

#include "ShellQuote.h"

namespace weft::cli {

namespace {

std::string header(const SlurmOptions& options, const std::string& jobName) {
    std::string text = "#!/bin/bash\n";
    text += "#SBATCH --job-name=" + jobName + "\n";
    if (options.partition) text += "#SBATCH --partition=" + *options.partition + "\n";
    // One run is one process on one thread (its results do not depend on the machine).
    text += "#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n";
    return text;
}

std::string pluginArguments(const SlurmOptions& options) {
    std::string text;
    for (const std::string& dir : options.pluginDirs) text += " --plugin-dir " + shellQuote(dir);
    return text;
}

}  // namespace

std::string slurmArrayScript(const SlurmOptions& options) {
    const std::string stem = options.sweepFile.stem().string();
    std::string text = header(options, "weft-sweep-" + stem);
    text += "#SBATCH --array=0-" + std::to_string(options.runs - 1);
    if (options.maxParallel) text += "%" + std::to_string(*options.maxParallel);
    text += "\n#SBATCH --output=" + (options.out / "logs" / "slurm_%A_%a.log").string() + "\n";
    text += "# Written by weft sweep --slurm: each task is one run of the sweep, into its folder\n";
    text += "# of " + options.out.string() + ", with its manifest.\n";
    text += "exec " + shellQuote(options.executable.string()) + " sweep " +
            shellQuote(options.sweepFile.string()) + " --out " + shellQuote(options.out.string()) +
            " --index \"$SLURM_ARRAY_TASK_ID\" --quiet" + (options.force ? " --force" : "") +
            pluginArguments(options) + "\n";
    return text;
}

std::string slurmCollectScript(const SlurmOptions& options) {
    std::string text = header(options, "weft-sweep-summary");
    text += "#SBATCH --output=" + (options.out / "logs" / "slurm_%j_summary.log").string() + "\n";
    text += "# Written by weft sweep --slurm: the summary of the runs' manifests, once the array\n";
    text += "# has ended (sbatch --dependency=afterany:ARRAY_JOB_ID).\n";
    text += "exec " + shellQuote(options.executable.string()) + " sweep --collect " +
            shellQuote(options.out.string()) + "\n";
    return text;
}

}  // namespace weft::cli
