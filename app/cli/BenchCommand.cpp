// weft bench: the standard scene drape-N for each integrator preset, size and thread count;
// one `bench ...` line per case on stdout as it finishes, then a table.

#include "Arguments.h"
#include "BenchReport.h"
#include "Commands.h"
#include "DrapeScene.h"
#include "ExitCodes.h"
#include "PluginLoading.h"
#include "ProgressBar.h"

#include <weft/ClothBuilder.h>
#include <weft/SceneIO.h>
#include <weft/Simulation.h>
#include <weft/Stats.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <stdexcept>

namespace weft::cli {

namespace {

namespace fs = std::filesystem;

struct BenchOptions {
    std::vector<int> sizes{32, 64, 128, 256};
    std::vector<std::string> integrators;  // empty: every preset
    std::vector<int> threads{1, 2};
    double seconds = 1.0;
    int repeat = 3;
    fs::path presets;
    bool quiet = false;
};

struct Preset {
    std::string integrator;
    fs::path file;
};

std::vector<std::string> splitList(const std::string& option, const std::string& text) {
    std::vector<std::string> items;
    std::size_t start = 0;
    for (;;) {
        const std::size_t comma = text.find(',', start);
        items.push_back(text.substr(start, comma == std::string::npos ? std::string::npos
                                                                      : comma - start));
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    for (const std::string& item : items)
        if (item.empty())
            throw UsageError(option + " expects a comma-separated list, got '" + text + "'");
    return items;
}

std::vector<int> integerList(const Arguments& args, const std::string& option, int min, int max,
                             std::vector<int> fallback) {
    const auto text = args.value(option);
    if (!text) return fallback;
    std::vector<int> values;
    for (const std::string& item : splitList(option, *text)) {
        int n = 0;
        const auto [end, error] = std::from_chars(item.data(), item.data() + item.size(), n);
        if (error != std::errc() || end != item.data() + item.size())
            throw UsageError(option + " expects integers, got '" + item + "'");
        if (n < min || n > max)
            throw UsageError(option + " values must be between " + std::to_string(min) + " and " +
                             std::to_string(max) + ", got " + item);
        values.push_back(n);
    }
    return values;
}

// Installed and build trees alike: bin/weft and share/weft/scenes/bench.
fs::path defaultPresetDirectory() {
    std::error_code error;
    const fs::path exe = fs::read_symlink("/proc/self/exe", error);
    if (error) return "scenes/bench";
    return exe.parent_path().parent_path() / "share" / "weft" / "scenes" / "bench";
}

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

struct CaseRun {
    BenchResult result;
    bool ok = false;
    std::string failure;
};

class Bench {
public:
    Bench(const BenchOptions& options, const Registry& registry)
        : options_(options), registry_(registry), progress_(!options.quiet) {}

    // Runs one preset at one size for every thread count; false when the preset itself is
    // bad input (the message is printed).
    bool runPreset(const Preset& preset, int n, std::vector<CaseRun>& runs, int& done, int total) {
        for (int threads : options_.threads) {
            Scene scene;
            try {
                scene = loadScene(preset.file, registry_);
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
            runs.push_back(runCase(scene, *simulation, preset.integrator, threads, done, total));
            ++done;
        }
        return true;
    }

    void finish() { progress_.finish(); }

private:
    CaseRun runCase(Scene& scene, Simulation& simulation, const std::string& integrator,
                    int threads, int done, int total) {
        CaseRun run;
        BenchResult& r = run.result;
        r.scene = scene.name;
        r.integrator = integrator;
        r.threads = threads;
        r.particles = simulation.cloth().particleCount();
        r.springs = simulation.cloth().springs.size();
        const double dt = simulation.timeStep();
        r.steps = std::max(1LL, static_cast<long long>(std::ceil(options_.seconds / dt - 1e-9)));
        r.simulatedSeconds = double(r.steps) * dt;
        simulation.setThreads(threads);

        const std::string label =
            r.scene + " " + integrator + " threads=" + std::to_string(threads);
        // Untimed warm-up: the caches, the first allocations and the worker threads.
        const long long warmUp = std::min(r.steps, std::max(10LL, r.steps / 10));
        std::vector<double> walls;
        try {
            for (long long s = 0; s < warmUp; ++s) simulation.step();
            for (int repeat = 0; repeat < options_.repeat; ++repeat) {
                simulation.reset();
                const auto start = std::chrono::steady_clock::now();
                for (long long s = 1; s <= r.steps; ++s) {
                    simulation.step();
                    if ((s & 255) == 0) {
                        const double fraction =
                            (double(done) +
                             (double(repeat) + double(s) / double(r.steps)) / options_.repeat) /
                            double(total);
                        progress_.update(fraction, label + ", repeat " +
                                                       std::to_string(repeat + 1) + "/" +
                                                       std::to_string(options_.repeat));
                    }
                }
                walls.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                                              start)
                                    .count());
            }
        } catch (const SimulationError& e) {
            run.failure = e.what();
            return run;
        }
        std::sort(walls.begin(), walls.end());
        const std::size_t mid = walls.size() / 2;
        r.wallSeconds = walls.size() % 2 ? walls[mid] : 0.5 * (walls[mid - 1] + walls[mid]);
        const ClothStats stats = measure(simulation.cloth());
        r.maxStrain = stats.maxStrain;
        r.meanAbsStrain = stats.meanAbsStrain;
        run.ok = true;
        return run;
    }

    const BenchOptions& options_;
    const Registry& registry_;
    ProgressBar progress_;
};

}  // namespace

int benchCommand(const std::vector<std::string>& rawArgs) {
    BenchOptions options;
    std::optional<Arguments> parsed;
    try {
        parsed.emplace(rawArgs,
                       std::set<std::string>{"--sizes", "--integrators", "--threads", "--seconds",
                                             "--repeat", "--presets", "--plugin-dir"},
                       std::set<std::string>{"--quiet"});
        const Arguments& args = *parsed;
        if (!args.positionals().empty())
            throw UsageError("bench takes no scene file: it runs drape-N");
        options.sizes = integerList(args, "--sizes", 2, 2048, options.sizes);
        options.threads = integerList(args, "--threads", 1, 256, options.threads);
        if (const auto list = args.value("--integrators"))
            options.integrators = splitList("--integrators", *list);
        options.seconds = args.real("--seconds", 1e-6, 1e6).value_or(options.seconds);
        options.repeat =
            static_cast<int>(args.integer("--repeat", 1, 1000).value_or(options.repeat));
        options.quiet = args.has("--quiet");
        options.presets = args.value("--presets").value_or(defaultPresetDirectory().string());
    } catch (const UsageError& e) {
        std::cerr << "weft bench: " << e.what() << "\n";
        return kExitBadInput;
    }

    auto registry = loadRegistry(parsed->values("--plugin-dir"), options.quiet);
    std::vector<Preset> presets;
    try {
        const auto available = findPresets(options.presets);
        auto loaded = [&](const std::string& type) {
            const ComponentInfo* info = registry->find(type);
            return info && info->kind == ComponentKind::Integrator;
        };
        if (options.integrators.empty()) {
            for (const auto& [integrator, file] : available) {
                if (loaded(integrator))
                    presets.push_back({integrator, file});
                else if (!options.quiet)
                    std::cerr << "weft bench: note: skipping " << file.string()
                              << ": no integrator '" << integrator << "' is loaded\n";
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
    } catch (const UsageError& e) {
        std::cerr << "weft bench: " << e.what() << "\n";
        return kExitBadInput;
    }

    Bench bench(options, *registry);
    std::vector<CaseRun> runs;
    int done = 0;
    const int total = int(presets.size() * options.sizes.size() * options.threads.size());
    for (const Preset& preset : presets) {
        for (int n : options.sizes) {
            const std::size_t before = runs.size();
            if (!bench.runPreset(preset, n, runs, done, total)) {
                bench.finish();
                return kExitBadInput;
            }
            bench.finish();
            for (std::size_t k = before; k < runs.size(); ++k) {
                const CaseRun& run = runs[k];
                if (run.ok)
                    std::cout << benchLine(run.result) << std::endl;
                else
                    std::cerr << "weft bench: " << run.result.scene << " " << run.result.integrator
                              << " threads=" << run.result.threads
                              << ": simulation failed: " << run.failure << "\n";
            }
        }
    }
    std::vector<BenchResult> results;
    bool failed = false;
    for (const CaseRun& run : runs) {
        if (run.ok)
            results.push_back(run.result);
        else
            failed = true;
    }
    std::cout << "\n" << benchTable(results);
    return failed ? kExitSimulationFailed : kExitSuccess;
}

}  // namespace weft::cli
