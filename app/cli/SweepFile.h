#pragma once
// The sweep file (`weft_sweep: 1`, docs/sweeps.md): the base scene, the parameters to vary
// and how, the duration and what each run keeps, as written, with the place of every key
// and value so that a problem found later (an unknown parameter) points at the file.

#include <weft/SceneIO.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace weft::cli {

inline constexpr int kSweepFormatVersion = 1;

// Where something was written in the sweep file, 1-based.
struct SweepPlace {
    int line = 0;
    int column = 0;
};

// A value as written: the text of a scalar, or the items of a one-line list joined by commas
// (`[0, -9.81, 0]` is "0,-9.81,0"), read by the `--set` grammar once its parameter is known.
struct SweepValueText {
    std::string text;
    SweepPlace place;
};

// One entry of `vary:`: a list of values, or a range of a real or int parameter.
struct SweepAxis {
    std::string parameter;  // NAME.PARAM
    SweepPlace place;       // of the key
    enum class Kind { List, Range } kind = Kind::List;
    std::vector<SweepValueText> values;  // List
    double from = 0, to = 0;             // Range
    long long count = 0;                 // Range on a grid
    bool countGiven = false;
    bool log = false;       // Range: evenly spaced logarithms
    SweepPlace rangePlace;  // Range: of the map
};

// One entry of `combinations:`: parameters set together.
struct SweepCombination {
    std::vector<std::pair<std::string, SweepValueText>> values;  // NAME.PARAM, value
    std::vector<SweepPlace> keyPlaces;                           // of each key
};

struct SweepKeep {
    bool stats = false;      // stats.csv, the rows of `weft run --stats`
    bool lastFrame = false;  // last_frame.obj, the cloth at the end
    std::vector<std::pair<std::string, SweepPlace>> exports;  // paths in the run's folder
};

struct SweepFile {
    std::filesystem::path file;   // as given
    std::string sha256;           // of the file's bytes: the sweep's identity
    std::filesystem::path scene;  // resolved against the sweep file's folder
    SweepPlace scenePlace;
    std::optional<double> duration;  // simulated seconds, or
    std::optional<long long> steps;
    std::vector<SweepAxis> vary;
    std::vector<SweepCombination> combinations;
    std::optional<long long> randomRuns;  // `sample: {random: N, seed: S}`
    std::uint64_t seed = 0;
    SweepPlace samplePlace;
    SweepKeep keep;
    double frameRate = 30.0;         // exported frames (and statistics rows) per second
    std::optional<long long> every;  // or a frame every this many steps
};

// Every problem of a sweep file, each with file:line:column.
class SweepError : public std::runtime_error {
public:
    explicit SweepError(std::vector<Diagnostic> diagnostics);
    const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

private:
    std::vector<Diagnostic> diagnostics_;
};

// Reads and checks the file's form (not yet its parameters: that needs the scene). Throws
// SweepError.
SweepFile readSweepFile(const std::filesystem::path& file);
// The same from the file's text: `file` names it in messages, and `scene` resolves against
// its folder.
SweepFile parseSweepFile(const std::string& text, const std::filesystem::path& file);

}  // namespace weft::cli
