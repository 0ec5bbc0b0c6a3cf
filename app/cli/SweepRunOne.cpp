#include "SweepRunOne.h"

#include "ExitCodes.h"
#include "RunExecution.h"
#include "Sha256.h"

#include <weft/AtomicFile.h>
#include <weft/ObjWriter.h>
#include <weft/SceneIO.h>

#include <iostream>
#include <sstream>
#include <unistd.h>

namespace weft::cli {

namespace fs = std::filesystem;

namespace {

fs::path absoluteNormal(const fs::path& path) { return fs::absolute(path).lexically_normal(); }

std::string hostName() {
    char name[256] = {};
    if (gethostname(name, sizeof name - 1) != 0) return {};
    return name;
}

// A file path of the scene, written for a scene file in `runDir`: relative to it, so that the
// resolved scene loads from its folder as the base scene did from its own.
std::string rebased(const Scene& scene, const std::string& path, const fs::path& runDir) {
    if (path.empty() || fs::path(path).is_absolute()) return path;
    const fs::path target = absoluteNormal(scene.baseDirectory() / path);
    const fs::path relative = target.lexically_relative(absoluteNormal(runDir));
    return relative.empty() ? target.string() : relative.string();
}

// The files the run reads, with where the scene names them: the sweep, the scene, the
// cloth's mesh and texture, each file parameter.
std::vector<std::pair<std::string, fs::path>> inputFiles(const SweepPlan& plan,
                                                         const Scene& scene) {
    std::vector<std::pair<std::string, fs::path>> files{{"sweep", plan.file.file},
                                                        {"scene", plan.file.scene}};
    auto add = [&](const std::string& role, const std::string& path) {
        if (path.empty()) return;
        files.emplace_back(role, fs::path(path).is_absolute() ? fs::path(path)
                                                              : scene.baseDirectory() / path);
    };
    add("cloth.mesh", scene.cloth.mesh);
    add("cloth.texture", scene.cloth.texture);
    for (const Component* component : scene.components())
        for (const Parameter& parameter : component->params().all())
            if (parameter.spec.type == ParamType::File)
                add(component->name() + "." + parameter.spec.name,
                    std::get<std::string>(parameter.get()));
    return files;
}

RunManifest startManifest(const SweepPlan& plan, long long index) {
    RunManifest manifest;
    manifest.sweepFile = plan.file.file.filename().string();
    manifest.sweepSha256 = plan.file.sha256;
    manifest.runCount = plan.runCount;
    manifest.run = plan.run(index);
    manifest.runName = runFolderName(index, plan.runCount);
    manifest.host = hostName();
    manifest.start = utcNow();
    return manifest;
}

// The message names the run's files from the output folder (run_00042/scene.yaml:12:3: ...),
// so that the manifest is the same whatever --out the sweep was given.
std::string fromOutputFolder(std::string message, const fs::path& runDir) {
    const std::string full = runDir.string() + "/";
    const std::string shortName = runDir.filename().string() + "/";
    for (auto at = message.find(full); at != std::string::npos; at = message.find(full, at))
        message.replace(at, full.size(), shortName);
    return message;
}

void writeManifest(const fs::path& runDir, RunManifest& manifest) {
    if (manifest.end.empty()) manifest.end = utcNow();
    manifest.message = fromOutputFolder(manifest.message, runDir);
    writeFileAtomically(runDir / "manifest.json", manifestJson(manifest));
}

}  // namespace

std::string manifestPath(const SweepPlan& plan, const fs::path& file) {
    const fs::path base = absoluteNormal(plan.file.file).parent_path();
    const fs::path target = absoluteNormal(file);
    const fs::path relative = target.lexically_relative(base);
    return relative.empty() ? target.string() : relative.string();
}

RunManifest manifestOfLostRun(const SweepPlan& plan, long long index, const std::string& why) {
    RunManifest manifest = startManifest(plan, index);
    manifest.start.clear();
    manifest.end = utcNow();
    manifest.exitCode = kExitSimulationFailed;
    manifest.message = why;
    return manifest;
}

int runSweepIndex(const SweepPlan& plan, Scene& scene, const Registry& registry,
                  const fs::path& out, long long index) {
    RunManifest manifest = startManifest(plan, index);
    const fs::path runDir = out / manifest.runName;
    fs::create_directories(runDir);
    // A manifest left by an earlier execution says nothing about this one.
    fs::remove(runDir / "manifest.json");

    for (const SweepAssignment& assignment : manifest.run.assignments)
        applyAssignment(scene, assignment);
    for (const auto& [role, file] : inputFiles(plan, scene))
        manifest.inputs.push_back({role, manifestPath(plan, file),
                                   sha256OfFile(file).value_or("")});

    // The resolved scene: the base scene with the run's parameters, its paths seen from the
    // run's folder. The run simulates this file, so `weft run run_NNNNN/scene.yaml` repeats it.
    scene.cloth.mesh = rebased(scene, scene.cloth.mesh, runDir);
    scene.cloth.texture = rebased(scene, scene.cloth.texture, runDir);
    for (Component* component : scene.components())
        for (const Parameter& parameter : component->params().all())
            if (parameter.spec.type == ParamType::File)
                component->params().set(parameter.spec.name,
                                        rebased(scene, std::get<std::string>(parameter.get()),
                                                runDir));
    const fs::path resolved = runDir / "scene.yaml";
    saveScene(scene, resolved);
    manifest.files.push_back("scene.yaml");

    std::ostringstream messages;
    auto loaded = loadRunnableScene(resolved.string(), registry, {}, messages);
    std::cerr << messages.str();
    if (!loaded) {
        manifest.exitCode = kExitBadInput;
        manifest.message = messages.str();
        while (!manifest.message.empty() && manifest.message.back() == '\n')
            manifest.message.pop_back();
        writeManifest(runDir, manifest);
        return manifest.exitCode;
    }
    const double dt = loaded->simulation->timeStep();
    RunPlan runPlan;
    runPlan.threads = 1;
    runPlan.steps = plan.file.steps
                        ? *plan.file.steps
                        : stepsForDuration(plan.file.duration.value_or(kDefaultDuration), dt);
    runPlan.exportOptions.frameRate = plan.file.frameRate;
    runPlan.every = plan.file.every.value_or(defaultFrameInterval(plan.file.frameRate, dt));
    if (plan.file.keep.stats) runPlan.statsFile = runDir / "stats.csv";
    if (!plan.file.keep.exports.empty())
        runPlan.exportPath = runDir / plan.file.keep.exports.front().first;
    manifest.threads = runPlan.threads;
    manifest.plannedSteps = runPlan.steps;

    std::string refusal;
    auto writer = prepareExport(*loaded, runPlan, &refusal);
    RunOutcome outcome;
    if (runPlan.exportPath && !writer) {
        outcome.exitCode = kExitBadInput;
        outcome.message = refusal;
    } else {
        outcome = executeRun(*loaded, registry, runPlan, std::move(writer));
    }
    manifest.wallSeconds = outcome.wallSeconds;
    manifest.exitCode = outcome.exitCode;
    manifest.message = outcome.message;
    if (runPlan.statsFile && fs::exists(*runPlan.statsFile)) manifest.files.push_back("stats.csv");
    if (outcome.exitCode == kExitSuccess) {
        manifest.figures = outcome.figures;
        if (runPlan.exportPath) manifest.files.push_back(plan.file.keep.exports.front().first);
        if (plan.file.keep.lastFrame) {
            try {
                writeObj(runDir / "last_frame.obj", loaded->simulation->cloth());
                manifest.files.push_back("last_frame.obj");
            } catch (const std::runtime_error& e) {
                manifest.exitCode = kExitBadInput;
                manifest.message = e.what();
                manifest.figures.reset();
            }
        }
    }
    if (!manifest.message.empty())
        std::cerr << "weft sweep: " << manifest.runName << ": " << manifest.message << "\n";
    writeManifest(runDir, manifest);
    return manifest.exitCode;
}

}  // namespace weft::cli
