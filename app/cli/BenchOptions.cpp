#include "BenchOptions.h"

#include "Arguments.h"

#include <charconv>
#include <set>

namespace weft::cli {

namespace {

namespace fs = std::filesystem;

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

}  // namespace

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

BenchOptions parseBenchOptions(const std::vector<std::string>& rawArgs) {
    const Arguments args(rawArgs,
                         std::set<std::string>{"--sizes", "--cases", "--integrators", "--scenes",
                                               "--threads", "--seconds", "--repeat", "--presets",
                                               "--plugin-dir"},
                         std::set<std::string>{"--quiet"});
    if (!args.positionals().empty())
        throw UsageError("bench takes no scene file as an argument: name scenes with --scenes "
                         "LIST (names in the scenes folder or YAML paths)");
    BenchOptions options;
    options.sizes = integerList(args, "--sizes", 2, 2048, options.sizes);
    options.threads = integerList(args, "--threads", 1, 256, options.threads);
    if (const auto list = args.value("--integrators"))
        options.integrators = splitList("--integrators", *list);
    if (const auto list = args.value("--scenes")) options.scenes = splitList("--scenes", *list);
    if (const auto list = args.value("--cases")) {
        options.drape = options.swing = false;
        for (const std::string& item : splitList("--cases", *list)) {
            if (item == "drape")
                options.drape = true;
            else if (item == "swing")
                options.swing = true;
            else
                throw UsageError("--cases expects drape, swing or both, got '" + item + "'");
        }
    }
    options.runDrape = options.scenes.empty() || args.has("--sizes") || args.has("--integrators") ||
                       args.has("--presets") || args.has("--cases");
    options.seconds = args.real("--seconds", 1e-6, 1e6);
    options.repeat = static_cast<int>(args.integer("--repeat", 1, 1000).value_or(options.repeat));
    options.quiet = args.has("--quiet");
    options.presets = args.value("--presets").value_or(defaultPresetDirectory().string());
    options.pluginDirs = args.values("--plugin-dir");
    return options;
}

}  // namespace weft::cli
