#pragma once
// What `weft bench` was asked to run: drape-N at sizes and integrators, scene files, or both,
// with the thread counts, durations and repeats that apply to every case.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace weft::cli {

struct BenchOptions {
    // drape-N runs unless only --scenes was given (then it runs when --sizes, --integrators
    // or --presets asks for it too).
    bool runDrape = true;
    std::vector<int> sizes{32, 64, 128, 256};
    // Which of the standard scenes run at each size: drape-N (damped, as the presets say) and
    // swing-N (the same with no damping anywhere, reporting the energy kept).
    bool drape = true;
    bool swing = false;
    std::vector<std::string> integrators;  // empty: every preset
    std::filesystem::path presets;
    // The items of --scenes as given: scene names or YAML paths, each perhaps with :SECONDS.
    std::vector<std::string> scenes;
    std::vector<int> threads{1, 2};
    // Simulated seconds of every case when --seconds is given; otherwise each kind's default.
    std::optional<double> seconds;
    int repeat = 3;
    std::vector<std::string> pluginDirs;
    bool quiet = false;
};

// Simulated seconds when neither --seconds nor a scene's :SECONDS says otherwise.
inline constexpr double kDrapeSeconds = 1.0;
inline constexpr double kSceneSeconds = 3.0;

// Parses the arguments after `bench`; throws UsageError naming the option.
BenchOptions parseBenchOptions(const std::vector<std::string>& args);

// "a,b,c" -> {"a", "b", "c"}; throws UsageError naming the option for an empty item.
std::vector<std::string> splitList(const std::string& option, const std::string& text);

}  // namespace weft::cli
