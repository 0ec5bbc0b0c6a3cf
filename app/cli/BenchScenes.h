#pragma once
// The scene files that `weft bench --scenes` times besides (or instead of) drape-N: which
// file each item of the list names, and for how long to run it.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace weft::cli {

struct BenchScene {
    std::string name;  // in the report: the file's stem ("sphere" for scenes/sphere.yaml)
    std::filesystem::path file;
    std::optional<double> seconds;  // simulated seconds given as NAME:SECONDS
};

// The folder of named scenes: share/weft/scenes beside the bin/ folder of weft when it holds
// the scenes (an install), otherwise the scenes/ folder of the source tree weft was built from.
std::filesystem::path defaultSceneDirectory();

// Resolves the items of --scenes. An item is a path when it contains a '/' or ends in .yaml,
// and otherwise the name of a file NAME.yaml of `directory`; either may end in :SECONDS.
// Throws UsageError for a scene that does not exist, listing the named scenes available.
std::vector<BenchScene> resolveBenchScenes(const std::vector<std::string>& items,
                                           const std::filesystem::path& directory);

}  // namespace weft::cli
