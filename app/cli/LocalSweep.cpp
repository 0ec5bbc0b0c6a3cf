#include "LocalSweep.h"

#include "ChildProcesses.h"
#include "ExitCodes.h"
#include "ProgressBar.h"
#include "SweepRunOne.h"
#include "SweepSummary.h"

#include <weft/AtomicFile.h>

#include <cerrno>
#include <cstring>
#include <iostream>
#include <map>

namespace weft::cli {

namespace fs = std::filesystem;

namespace {

fs::path absoluteNormal(const fs::path& path) { return fs::absolute(path).lexically_normal(); }

}  // namespace

int reportTally(const SweepTally& tally, const fs::path& out, long long skipped) {
    std::cout << "weft sweep: " << tally.runs << " runs: " << tally.done << " done, "
              << tally.failed << " failed";
    if (tally.missing) std::cout << ", " << tally.missing << " without a manifest";
    if (skipped) std::cout << " (" << skipped << " done before, skipped)";
    std::cout << "; summary in " << (out / "summary.csv").string() << "\n";
    for (const std::string& failure : tally.failures) std::cout << "  failed: " << failure << "\n";
    return tally.failed || tally.missing ? kExitSimulationFailed : kExitSuccess;
}

int runSweepLocally(const SweepPlan& plan, const fs::path& out, const Arguments& args, int jobs) {
    const fs::path sweepFolder = absoluteNormal(plan.file.file).parent_path();
    std::vector<long long> todo;
    long long skipped = 0;
    for (long long index = 0; index < plan.runCount; ++index) {
        const fs::path manifest = out / runFolderName(index, plan.runCount) / "manifest.json";
        if (args.has("--resume") && manifestSaysDone(manifest, plan.file.sha256, sweepFolder))
            ++skipped;
        else
            todo.push_back(index);
    }
    try {
        fs::create_directories(out / "logs");
    } catch (const fs::filesystem_error& e) {
        std::cerr << "weft sweep: " << out.string() << ": " << e.code().message() << "\n";
        return kExitBadInput;
    }
    const std::string executable = currentExecutable().string();
    std::vector<std::string> common{"--out", out.string(), "--quiet"};
    if (args.has("--force")) common.push_back("--force");
    for (const std::string& dir : args.values("--plugin-dir")) {
        common.push_back("--plugin-dir");
        common.push_back(dir);
    }
    ProgressBar progress(!args.has("--quiet"));
    std::map<pid_t, long long> running;
    std::size_t next = 0;
    long long finished = 0, failed = 0;
    auto show = [&] {
        progress.update(todo.empty() ? 1.0 : double(finished) / double(todo.size()),
                        std::to_string(finished) + "/" + std::to_string(todo.size()) + " runs, " +
                            std::to_string(failed) + " failed, " + std::to_string(running.size()) +
                            " running");
    };
    while (next < todo.size() || !running.empty()) {
        while (running.size() < std::size_t(jobs) && next < todo.size()) {
            const long long index = todo[next++];
            const std::string name = runFolderName(index, plan.runCount);
            fs::create_directories(out / name);
            // Only the run about to start writes this manifest: a crash leaves none.
            fs::remove(out / name / "manifest.json");
            std::vector<std::string> runArgs{"sweep", plan.file.file.string(), "--index",
                                             std::to_string(index)};
            runArgs.insert(runArgs.end(), common.begin(), common.end());
            const auto pid = startProcess(executable, runArgs, out / "logs" / (name + ".log"));
            if (!pid) {
                writeFileAtomically(out / name / "manifest.json",
                                    manifestJson(manifestOfLostRun(
                                        plan, index,
                                        std::string("could not start: ") + std::strerror(errno))));
                ++finished;
                ++failed;
                continue;
            }
            running[*pid] = index;
        }
        show();
        const auto ended = waitForChild();
        if (!ended) break;
        const auto found = running.find(ended->pid);
        if (found == running.end()) continue;
        const long long index = found->second;
        running.erase(found);
        ++finished;
        const std::string name = runFolderName(index, plan.runCount);
        const fs::path manifest = out / name / "manifest.json";
        if (!fs::exists(manifest)) {
            const std::string why =
                ended->exited
                    ? "the run exited with " + std::to_string(ended->code) + " without a manifest"
                    : std::string("the run was killed by signal ") + std::to_string(ended->code) +
                          " (" + strsignal(ended->code) + ")";
            writeFileAtomically(manifest, manifestJson(manifestOfLostRun(
                                              plan, index, why + "; see logs/" + name + ".log")));
        }
        if (!ended->exited || ended->code != 0) ++failed;
        show();
    }
    progress.finish();
    try {
        return reportTally(writeSummary(out), out, skipped);
    } catch (const std::runtime_error& e) {
        std::cerr << "weft sweep: " << e.what() << "\n";
        return kExitBadInput;
    }
}

}  // namespace weft::cli
