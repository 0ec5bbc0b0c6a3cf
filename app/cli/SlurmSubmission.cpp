#include "SlurmSubmission.h"

#include "ChildProcesses.h"
#include "ExitCodes.h"
#include "SlurmScripts.h"

#include <weft/AtomicFile.h>

#include <cerrno>
#include <cstring>
#include <iostream>

namespace weft::cli {

namespace fs = std::filesystem;

namespace {

fs::path absoluteNormal(const fs::path& path) { return fs::absolute(path).lexically_normal(); }

}  // namespace

int writeSlurmJobs(const SweepPlan& plan, const fs::path& out, const Arguments& args) {
    SlurmOptions options;
    options.executable = currentExecutable();
    options.sweepFile = absoluteNormal(plan.file.file);
    options.out = absoluteNormal(out);
    options.runs = plan.runCount;
    options.partition = args.value("--partition");
    options.maxParallel = args.integer("--max-parallel", 1, 1'000'000);
    options.force = args.has("--force");
    for (const std::string& dir : args.values("--plugin-dir"))
        options.pluginDirs.push_back(absoluteNormal(dir).string());
    const fs::path arrayScript = options.out / "sweep.sbatch";
    const fs::path collectScript = options.out / "summary.sbatch";
    try {
        fs::create_directories(options.out / "logs");
        writeFileAtomically(arrayScript, slurmArrayScript(options));
        writeFileAtomically(collectScript, slurmCollectScript(options));
    } catch (const std::exception& e) {
        std::cerr << "weft sweep: " << e.what() << "\n";
        return kExitBadInput;
    }
    if (!args.has("--submit")) {
        std::cout << "weft sweep: " << plan.runCount << " runs in " << arrayScript.string() << "\n"
                  << "submit them with: sbatch " << arrayScript.string() << "\n"
                  << "then the summary with: sbatch --dependency=afterany:JOB_ID "
                  << collectScript.string() << " (or weft sweep --collect " << options.out.string()
                  << ")\n";
        return kExitSuccess;
    }
    auto submit = [](const std::vector<std::string>& arguments) -> std::optional<std::string> {
        const auto result = runAndCapture("sbatch", arguments);
        if (!result) {
            std::cerr << "weft sweep: cannot run sbatch: " << std::strerror(errno) << "\n";
            return std::nullopt;
        }
        if (!result->ended.exited || result->ended.code != 0) {
            std::cerr << "weft sweep: sbatch failed (exit " << result->ended.code << ")\n";
            return std::nullopt;
        }
        // --parsable prints JOB_ID or JOB_ID;CLUSTER.
        std::string id = result->out.substr(0, result->out.find_first_of(";\n"));
        return id;
    };
    const auto arrayJob = submit({"--parsable", arrayScript.string()});
    if (!arrayJob) return kExitBadInput;
    const auto summaryJob =
        submit({"--parsable", "--dependency=afterany:" + *arrayJob, collectScript.string()});
    if (!summaryJob) return kExitBadInput;
    std::cout << "weft sweep: submitted job array " << *arrayJob << " (" << plan.runCount
              << " runs) and summary job " << *summaryJob << "; results in " << options.out.string()
              << "\n";
    return kExitSuccess;
}

}  // namespace weft::cli
