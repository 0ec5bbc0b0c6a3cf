#include "BenchScenes.h"

#include "Arguments.h"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace weft::cli {

namespace {

namespace fs = std::filesystem;

bool isYamlPath(const std::string& text) {
    return text.find('/') != std::string::npos || text.ends_with(".yaml") || text.ends_with(".yml");
}

// "pile:5" -> ("pile", 5); an item whose text after its last ':' is no number keeps its colon.
std::pair<std::string, std::optional<double>> splitDuration(const std::string& item) {
    const std::size_t colon = item.rfind(':');
    if (colon == std::string::npos) return {item, std::nullopt};
    const std::string suffix = item.substr(colon + 1);
    double seconds = 0;
    const auto [end, error] =
        std::from_chars(suffix.data(), suffix.data() + suffix.size(), seconds);
    if (suffix.empty() || error != std::errc() || end != suffix.data() + suffix.size())
        return {item, std::nullopt};
    if (!std::isfinite(seconds) || seconds < 1e-6 || seconds > 1e6)
        throw UsageError("--scenes: the simulated seconds of '" + item +
                         "' must be between 1e-06 and 1e+06");
    return {item.substr(0, colon), seconds};
}

// "curtain, default, ground" or "none".
std::string namedScenes(const fs::path& directory) {
    std::vector<std::string> names;
    std::error_code error;
    for (const auto& entry : fs::directory_iterator(directory, error))
        if (entry.is_regular_file() && entry.path().extension() == ".yaml")
            names.push_back(entry.path().stem().string());
    std::sort(names.begin(), names.end());
    std::string list;
    for (const std::string& name : names) list += (list.empty() ? "" : ", ") + name;
    return list.empty() ? "none" : list;
}

}  // namespace

fs::path defaultSceneDirectory() {
    std::error_code error;
    const fs::path exe = fs::read_symlink("/proc/self/exe", error);
    if (!error) {
        const fs::path installed = exe.parent_path().parent_path() / "share" / "weft" / "scenes";
        if (fs::is_regular_file(installed / "default.yaml", error)) return installed;
    }
    return WEFT_SOURCE_SCENES_DIR;
}

std::vector<BenchScene> resolveBenchScenes(const std::vector<std::string>& items,
                                           const fs::path& directory) {
    std::vector<BenchScene> scenes;
    for (const std::string& item : items) {
        const auto [text, seconds] = splitDuration(item);
        if (text.empty()) throw UsageError("--scenes: '" + item + "' names no scene");
        BenchScene scene;
        scene.seconds = seconds;
        if (isYamlPath(text)) {
            scene.file = text;
            std::error_code error;
            if (!fs::is_regular_file(scene.file, error))
                throw UsageError("--scenes: no scene file " + text);
        } else {
            scene.file = directory / (text + ".yaml");
            std::error_code error;
            if (!fs::is_regular_file(scene.file, error))
                throw UsageError("--scenes: unknown scene '" + text + "': no " + text +
                                 ".yaml in " + directory.string() + " (scenes there: " +
                                 namedScenes(directory) + "; or give the path of a YAML file)");
        }
        scene.name = scene.file.stem().string();
        scenes.push_back(scene);
    }
    return scenes;
}

}  // namespace weft::cli
