// weft bench: the standard scene drape-N for each integrator preset, size and thread count,
// and scene files named with --scenes for each thread count; one `bench ...` line per case on
// stdout as it finishes, then a table.

#include "Arguments.h"
#include "BenchOptions.h"
#include "BenchReport.h"
#include "BenchScenes.h"
#include "BenchTimer.h"
#include "Commands.h"
#include "DrapeScene.h"
#include "ExitCodes.h"
#include "PluginLoading.h"
#include "SceneLoading.h"

#include <weft/ClothBuilder.h>
#include <weft/SceneIO.h>
#include <weft/Simulation.h>

#include <filesystem>
#include <iostream>
#include <map>
#include <stdexcept>

namespace weft::cli {

namespace {

namespace fs = std::filesystem;

struct Preset {
    std::string integrator;
    fs::path file;
};

// drape_<integrator>.yaml files, by integrator name.
std::map<std::string, fs::path> findPresets(const fs::path& directory) {
    std::map<std::string, fs::path> presets;
    std::error_code error;
    for (const auto& entry : fs::directory_iterator(directory, error)) {
        const std::string name = entry.path().filename().string();
        if (!entry.is_regular_file() || !name.starts_with("drape_") || !name.ends_with(".yaml"))
            continue;
        presets[name.substr(6, name.size() - 6 - 5)] = entry.path();
    }
    if (error)
        throw UsageError("cannot read the preset folder " + directory.string() + ": " +
                         error.message());
    return presets;
}

// The presets to run: those asked for, or every one whose integrator is loaded (naming the
// others). Throws UsageError.
std::vector<Preset> choosePresets(const BenchOptions& options, const Registry& registry) {
    std::vector<Preset> presets;
    const auto available = findPresets(options.presets);
    auto loaded = [&](const std::string& type) {
        const ComponentInfo* info = registry.find(type);
        return info && info->kind == ComponentKind::Integrator;
    };
    if (options.integrators.empty()) {
        for (const auto& [integrator, file] : available) {
            if (loaded(integrator))
                presets.push_back({integrator, file});
            else if (!options.quiet)
                std::cerr << "weft bench: note: skipping " << file.string() << ": no integrator '"
                          << integrator << "' is loaded\n";
        }
    } else {
        for (const std::string& integrator : options.integrators) {
            const auto found = available.find(integrator);
            if (found == available.end())
                throw UsageError("no preset drape_" + integrator + ".yaml in " +
                                 options.presets.string());
            if (!loaded(integrator))
                throw UsageError("the preset " + found->second.string() +
                                 " needs the integrator '" + integrator +
                                 "', which no loaded plugin provides");
            presets.push_back({integrator, found->second});
        }
    }
    if (presets.empty())
        throw UsageError("no preset to run in " + options.presets.string() +
                         " (files drape_<integrator>.yaml whose integrator is loaded)");
    return presets;
}

class Bench {
public:
    Bench(const BenchOptions& options, const Registry& registry, int total)
        : options_(options), registry_(registry), timer_(options.repeat, total, options.quiet) {}

    // Runs one preset at one size for every thread count, as drape-N or (swing) swing-N;
    // false when the preset itself is bad input (the message is printed).
    bool runPreset(const Preset& preset, int n, bool swing) {
        for (int threads : options_.threads) {
            Scene scene;
            try {
                scene = loadScene(preset.file, registry_);
                if (swing)
                    makeSwing(scene, n);
                else
                    makeDrape(scene, n);
            } catch (const SceneError& e) {
                for (const Diagnostic& d : e.diagnostics()) std::cerr << d.toString() << "\n";
                return false;
            } catch (const std::exception& e) {
                std::cerr << "weft bench: " << preset.file.string() << ": " << e.what() << "\n";
                return false;
            }
            if (!scene.integrator || scene.integrator->type() != preset.integrator) {
                std::cerr << "weft bench: " << preset.file.string() << ": the preset of '"
                          << preset.integrator << "' uses the integrator '"
                          << (scene.integrator ? scene.integrator->type() : "")
                          << "'; a preset is named drape_<its integrator type>.yaml\n";
                return false;
            }
            std::unique_ptr<Simulation> simulation;
            try {
                simulation = std::make_unique<Simulation>(scene);
            } catch (const std::exception& e) {
                std::cerr << locateProblem(scene, e, "cloth").toString() << "\n";
                return false;
            }
            BenchResult identity;
            identity.scene = scene.name;
            identity.integrator = preset.integrator;
            identity.drape = !swing;
            report(timer_.run(*simulation, identity, threads,
                              options_.seconds.value_or(kDrapeSeconds), swing));
        }
        return true;
    }

    // Runs a loaded scene file for every thread count; each run starts from its initial
    // state (BenchTimer resets it).
    void runScene(const BenchScene& benchScene, LoadedScene& loaded) {
        for (int threads : options_.threads) {
            BenchResult identity;
            identity.scene = benchScene.name;
            identity.integrator = loaded.scene.integrator->type();
            const double seconds =
                benchScene.seconds.value_or(options_.seconds.value_or(kSceneSeconds));
            report(timer_.run(*loaded.simulation, identity, threads, seconds));
        }
    }

    void finish() { timer_.finish(); }
    const std::vector<CaseRun>& runs() const { return runs_; }

private:
    void report(CaseRun run) {
        timer_.finish();
        if (run.ok)
            std::cout << benchLine(run.result) << std::endl;
        else
            std::cerr << "weft bench: " << run.result.scene << " " << run.result.integrator
                      << " threads=" << run.result.threads << ": simulation failed: " << run.failure
                      << "\n";
        runs_.push_back(std::move(run));
    }

    const BenchOptions& options_;
    const Registry& registry_;
    BenchTimer timer_;
    std::vector<CaseRun> runs_;
};

}  // namespace

int benchCommand(const std::vector<std::string>& rawArgs) {
    BenchOptions options;
    std::vector<BenchScene> scenes;
    try {
        options = parseBenchOptions(rawArgs);
        scenes = resolveBenchScenes(options.scenes, defaultSceneDirectory());
    } catch (const UsageError& e) {
        std::cerr << "weft bench: " << e.what() << "\n";
        return kExitBadInput;
    }

    auto registry = loadRegistry(options.pluginDirs, options.quiet);
    std::vector<Preset> presets;
    try {
        if (options.runDrape) presets = choosePresets(options, *registry);
    } catch (const UsageError& e) {
        std::cerr << "weft bench: " << e.what() << "\n";
        return kExitBadInput;
    }

    // Every scene file is loaded before anything runs, so that a bad one stops the bench
    // at once rather than after the cases before it.
    std::vector<std::unique_ptr<LoadedScene>> loadedScenes;
    for (const BenchScene& scene : scenes) {
        auto loaded = loadRunnableScene(scene.file.string(), *registry, {});
        if (!loaded) return kExitBadInput;
        if (!loaded->scene.integrator || !(loaded->simulation->timeStep() > 0)) {
            std::cerr << "weft bench: " << scene.file.string()
                      << ": the scene has no integrator with a time step to run\n";
            return kExitBadInput;
        }
        loadedScenes.push_back(std::move(loaded));
    }

    const std::size_t kinds = std::size_t(options.drape) + std::size_t(options.swing);
    const std::size_t cases =
        (presets.size() * options.sizes.size() * kinds + scenes.size()) * options.threads.size();
    Bench bench(options, *registry, int(cases));
    for (const Preset& preset : presets) {
        for (int n : options.sizes) {
            for (const bool swing : {false, true}) {
                if (swing ? !options.swing : !options.drape) continue;
                if (!bench.runPreset(preset, n, swing)) {
                    bench.finish();
                    return kExitBadInput;
                }
            }
        }
    }
    for (std::size_t k = 0; k < scenes.size(); ++k) bench.runScene(scenes[k], *loadedScenes[k]);
    bench.finish();

    std::vector<BenchResult> results;
    bool failed = false;
    for (const CaseRun& run : bench.runs()) {
        if (run.ok)
            results.push_back(run.result);
        else
            failed = true;
    }
    std::cout << "\n" << benchTable(results);
    return failed ? kExitSimulationFailed : kExitSuccess;
}

}  // namespace weft::cli
