#include "SweepCommandLines.h"

#include "ChildProcesses.h"
#include "RunExecution.h"
#include "ShellQuote.h"

namespace weft::cli {

namespace fs = std::filesystem;

namespace {

fs::path absoluteNormal(const fs::path& path) { return fs::absolute(path).lexically_normal(); }

// The integrator's time step in a run: the run's own when it sets one, the scene's otherwise.
double runTimeStep(const Scene& scene, const SweepRun& run) {
    for (const SweepAssignment& a : run.assignments) {
        const auto dot = a.parameter.find('.');
        if (scene.find(a.parameter.substr(0, dot)) == scene.integrator.get() &&
            a.parameter.substr(dot + 1) == "dt")
            return std::get<double>(a.value);
    }
    return scene.integrator ? scene.integrator->timeStep() : 1.0;
}

}  // namespace

void printRunCommands(std::ostream& stream, const SweepPlan& plan, const Scene& scene,
                      const fs::path& out, const std::vector<std::string>& pluginDirs) {
    const std::string weft = shellQuote(currentExecutable().string());
    const SweepFile& file = plan.file;
    for (long long index = 0; index < plan.runCount; ++index) {
        const SweepRun run = plan.run(index);
        const fs::path runDir = absoluteNormal(out / runFolderName(index, plan.runCount));
        std::string line = "mkdir -p " + shellQuote(runDir.string()) + " && " + weft + " run " +
                           shellQuote(absoluteNormal(file.scene).string());
        if (file.steps)
            line += " --steps " + std::to_string(*file.steps);
        else
            line += " --duration " + valueText(file.duration.value_or(kDefaultDuration));
        for (const SweepAssignment& a : run.assignments)
            line += " --set " + shellQuote(a.parameter + "=" + valueText(a.value));
        const bool exports = !file.keep.exports.empty();
        if (file.keep.stats) line += " --stats " + shellQuote((runDir / "stats.csv").string());
        if (exports)
            line += " --export " + shellQuote((runDir / file.keep.exports.front().first).string()) +
                    " --frame-rate " + valueText(file.frameRate);
        if (file.keep.stats || exports)
            line +=
                " --every " +
                std::to_string(file.every.value_or(defaultFrameInterval(file.frameRate,
                                                                        runTimeStep(scene, run))));
        for (const std::string& dir : pluginDirs) line += " --plugin-dir " + shellQuote(dir);
        stream << line << " --threads 1 --quiet\n";
    }
}

}  // namespace weft::cli
