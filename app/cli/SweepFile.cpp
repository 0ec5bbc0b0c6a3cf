#include "SweepFile.h"

#include "Sha256.h"

#include <weft/AnimationExport.h>
#include <weft/Parameter.h>

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <set>
#include <sstream>

namespace weft::cli {

SweepError::SweepError(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(diagnostics.empty() ? "bad sweep file" : diagnostics.front().toString()),
      diagnostics_(std::move(diagnostics)) {}

namespace {

SweepPlace placeOf(const YAML::Node& node) {
    const YAML::Mark mark = node.Mark();
    if (mark.line < 0) return {};
    return {mark.line + 1, mark.column + 1};
}

// Reads the file's nodes, collecting every problem rather than stopping at the first.
class Reader {
public:
    explicit Reader(std::string file) : file_(std::move(file)) {}

    void problem(SweepPlace place, const std::string& message) {
        problems_.push_back({file_, place.line, place.column, message});
    }
    void problem(const YAML::Node& node, const std::string& message) {
        problem(placeOf(node), message);
    }
    const std::vector<Diagnostic>& problems() const { return problems_; }

    // A map's key as text; a list or a map as a key (`{[a]: 1}`, `? {a: 1}`) is a problem.
    std::optional<std::string> key(const YAML::Node& node, const std::string& where) {
        if (node.IsScalar()) return node.Scalar();
        problem(node, where + (node.IsNull() ? ": a `:` with no key before it"
                                             : ": a key is a name, not a list or a map"));
        return std::nullopt;
    }

    // A number through the `--set` grammar, so that the sweep file reads 1e-3 or .5 as a
    // scene does.
    std::optional<double> real(const YAML::Node& node, const std::string& what) {
        if (!node.IsScalar()) {
            problem(node, what + ": expected a number");
            return std::nullopt;
        }
        ParamSpec spec;
        spec.name = what;
        spec.type = ParamType::Real;
        try {
            const double value =
                std::get<double>(checkValue(spec, parseValue(spec, node.Scalar(), ""), ""));
            return value;
        } catch (const ParameterError&) {
            problem(node, what + ": expected a finite number, got '" + node.Scalar() + "'");
            return std::nullopt;
        }
    }
    std::optional<long long> integer(const YAML::Node& node, const std::string& what,
                                     long long min) {
        const std::string text = node.IsScalar() ? node.Scalar() : std::string();
        ParamSpec spec;
        spec.name = what;
        spec.type = ParamType::Int;
        std::optional<long long> value;
        if (node.IsScalar() && text.find_first_of(".eE") == std::string::npos) {
            try {
                value = std::get<std::int64_t>(parseValue(spec, text, ""));
            } catch (const ParameterError&) {
            }
        }
        if (!value) {
            problem(node, what + ": expected an integer, got '" +
                              (node.IsScalar() ? text : "a collection") + "'");
            return std::nullopt;
        }
        if (*value < min) {
            problem(node, what + ": must be at least " + std::to_string(min) + ", got " + text);
            return std::nullopt;
        }
        return value;
    }
    // A value of a parameter: a scalar, or a one-line list of scalars (a vec3, an int list).
    std::optional<SweepValueText> value(const YAML::Node& node, const std::string& parameter) {
        if (node.IsScalar()) return SweepValueText{node.Scalar(), placeOf(node)};
        if (node.IsSequence()) {
            std::string text;
            for (const YAML::Node& item : node) {
                if (!item.IsScalar()) {
                    problem(item, parameter + ": a value is a scalar or a list of scalars");
                    return std::nullopt;
                }
                text += (text.empty() ? "" : ",") + item.Scalar();
            }
            return SweepValueText{text, placeOf(node)};
        }
        problem(node,
                parameter + ": expected a value, got " + (node.IsMap() ? "a map" : "nothing"));
        return std::nullopt;
    }

private:
    std::string file_;
    std::vector<Diagnostic> problems_;
};

bool isParameterName(const std::string& key) {
    const auto dot = key.find('.');
    return dot != std::string::npos && dot > 0 && dot + 1 < key.size();
}

void readAxis(Reader& reader, const std::string& parameter, const YAML::Node& key,
              const YAML::Node& node, SweepFile& sweep) {
    SweepAxis axis;
    axis.parameter = parameter;
    axis.place = placeOf(key);
    if (node.IsSequence()) {
        if (node.size() == 0) {
            reader.problem(node, parameter + ": an empty list of values gives no run");
            return;
        }
        for (const YAML::Node& item : node)
            if (auto value = reader.value(item, parameter)) axis.values.push_back(*value);
    } else if (node.IsMap()) {
        axis.kind = SweepAxis::Kind::Range;
        axis.rangePlace = placeOf(node);
        static const std::set<std::string> known{"from", "to", "count", "log"};
        for (const auto& entry : node)
            if (const auto key = reader.key(entry.first, parameter); key && !known.count(*key))
                reader.problem(entry.first, parameter + ": unknown key '" + *key +
                                                "' in a range; a range has from, to, count, log");
        if (!node["from"] || !node["to"]) {
            reader.problem(node, parameter + ": a range needs from and to");
            return;
        }
        const auto from = reader.real(node["from"], parameter + ".from");
        const auto to = reader.real(node["to"], parameter + ".to");
        if (from) axis.from = *from;
        if (to) axis.to = *to;
        axis.countGiven = bool(node["count"]);
        if (node["count"])
            if (const auto count = reader.integer(node["count"], parameter + ".count", 1))
                axis.count = *count;
        if (node["log"]) {
            const auto log = node["log"].IsScalar() ? node["log"].Scalar() : "";
            if (log == "true" || log == "false")
                axis.log = log == "true";
            else
                reader.problem(node["log"], parameter + ".log: expected true or false");
        }
        if (axis.log && from && to && (*from <= 0 || *to <= 0))
            reader.problem(node, parameter + ": a log range needs from and to above 0");
    } else if (node.IsScalar()) {
        // One value: the parameter set the same way in every run.
        axis.values.push_back({node.Scalar(), placeOf(node)});
    } else {
        reader.problem(key, parameter + ": expected a list of values or {from, to, count}");
        return;
    }
    sweep.vary.push_back(axis);
}

void readKeep(Reader& reader, const YAML::Node& node, SweepKeep& keep) {
    const auto readItem = [&](const YAML::Node& item) {
        if (!item.IsScalar()) {
            reader.problem(item, "keep: expected stats, last_frame or an export path");
            return;
        }
        const std::string word = item.Scalar();
        if (word == "stats") {
            keep.stats = true;
        } else if (word == "last_frame") {
            keep.lastFrame = true;
        } else {
            const std::filesystem::path path(word);
            bool inside = !path.is_absolute() && !word.empty();
            for (const auto& part : path) inside = inside && part != "..";
            if (!inside)
                reader.problem(item, "keep: '" + word +
                                         "': an export path is relative to the run's folder and "
                                         "stays inside it");
            else if (!keep.exports.empty())
                reader.problem(item, "keep: one export per run; '" + keep.exports.front().first +
                                         "' is the export already");
            else
                try {
                    exportFormatFor(path);  // the format from the extension, as weft run picks it
                    keep.exports.emplace_back(word, placeOf(item));
                } catch (const ExportError& e) {
                    reader.problem(item, std::string("keep: ") + e.what());
                }
        }
    };
    if (node.IsSequence()) {
        for (const YAML::Node& item : node) readItem(item);
    } else {
        readItem(node);
    }
}

}  // namespace

SweepFile readSweepFile(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in || std::filesystem::is_directory(file))
        throw SweepError({{file.string(), 0, 0, "cannot read the sweep file"}});
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return parseSweepFile(bytes.str(), file);
}

SweepFile parseSweepFile(const std::string& text, const std::filesystem::path& file) {
    SweepFile sweep;
    sweep.file = file;
    const std::string name = file.string();
    sweep.sha256 = sha256Hex(text);

    YAML::Node root;
    try {
        root = YAML::Load(text);
    } catch (const YAML::Exception& e) {
        throw SweepError({{name, e.mark.line + 1, e.mark.column + 1, e.msg}});
    }
    Reader reader(name);
    if (!root.IsMap()) throw SweepError({{name, 1, 1, "a sweep file is a map of keys"}});
    static const std::set<std::string> known{"weft_sweep", "scene",        "duration", "steps",
                                             "vary",       "combinations", "sample",   "keep",
                                             "frame_rate", "every",        "name"};
    for (const auto& entry : root) {
        const auto found = reader.key(entry.first, "the sweep file");
        if (!found) continue;
        const std::string& key = *found;
        if (!known.count(key))
            reader.problem(entry.first, "unknown key '" + key +
                                            "'; a sweep file has weft_sweep, scene, duration or "
                                            "steps, vary, combinations, sample, keep, frame_rate, "
                                            "every");
    }
    if (!root["weft_sweep"]) {
        reader.problem(SweepPlace{1, 1}, "missing `weft_sweep: 1` (the sweep format's version)");
    } else if (const auto version = reader.integer(root["weft_sweep"], "weft_sweep", 1);
               version && *version != kSweepFormatVersion) {
        reader.problem(root["weft_sweep"], "weft_sweep: version " + std::to_string(*version) +
                                               " is not known; this Weft reads version 1");
    }
    if (!root["scene"] || !root["scene"].IsScalar() || root["scene"].Scalar().empty()) {
        reader.problem(root["scene"] ? placeOf(root["scene"]) : SweepPlace{1, 1},
                       "scene: the base scene file is required");
    } else {
        const std::filesystem::path scene(root["scene"].Scalar());
        sweep.scene = scene.is_absolute() ? scene : file.parent_path() / scene;
        sweep.scenePlace = placeOf(root["scene"]);
    }
    if (root["duration"] && root["steps"])
        reader.problem(root["steps"], "give duration or steps, not both");
    if (root["duration"])
        if (const auto d = reader.real(root["duration"], "duration")) {
            if (*d < 0)
                reader.problem(root["duration"], "duration: must be at least 0");
            else
                sweep.duration = d;
        }
    if (root["steps"]) sweep.steps = reader.integer(root["steps"], "steps", 0);
    if (root["frame_rate"])
        if (const auto fps = reader.real(root["frame_rate"], "frame_rate")) {
            if (*fps <= 0)
                reader.problem(root["frame_rate"], "frame_rate: must be above 0");
            else
                sweep.frameRate = *fps;
        }
    if (root["every"]) sweep.every = reader.integer(root["every"], "every", 1);

    std::set<std::string> varied;
    if (const YAML::Node vary = root["vary"]) {
        if (!vary.IsMap()) {
            reader.problem(vary, "vary: expected a map of NAME.PARAM: values");
        } else {
            for (const auto& entry : vary) {
                const auto key = reader.key(entry.first, "vary");
                if (!key) continue;
                const std::string& parameter = *key;
                if (!isParameterName(parameter)) {
                    reader.problem(entry.first, "vary: '" + parameter + "' is not NAME.PARAM");
                    continue;
                }
                varied.insert(parameter);
                readAxis(reader, parameter, entry.first, entry.second, sweep);
            }
        }
    }
    if (const YAML::Node combinations = root["combinations"]) {
        if (!combinations.IsSequence() || combinations.size() == 0) {
            reader.problem(combinations,
                           "combinations: expected a list of maps of NAME.PARAM: value, not empty");
        } else {
            for (const YAML::Node& item : combinations) {
                if (!item.IsMap() || item.size() == 0) {
                    reader.problem(item, "combinations: each entry is a map of NAME.PARAM: value");
                    continue;
                }
                SweepCombination combination;
                for (const auto& entry : item) {
                    const auto key = reader.key(entry.first, "combinations");
                    if (!key) continue;
                    const std::string& parameter = *key;
                    if (!isParameterName(parameter)) {
                        reader.problem(entry.first,
                                       "combinations: '" + parameter + "' is not NAME.PARAM");
                        continue;
                    }
                    if (varied.count(parameter)) {
                        reader.problem(entry.first, "combinations: " + parameter +
                                                        " is in vary too; give it in one place");
                        continue;
                    }
                    if (auto value = reader.value(entry.second, parameter)) {
                        combination.values.emplace_back(parameter, *value);
                        combination.keyPlaces.push_back(placeOf(entry.first));
                    }
                }
                sweep.combinations.push_back(combination);
            }
        }
    }
    if (const YAML::Node sample = root["sample"]) {
        sweep.samplePlace = placeOf(sample);
        if (sample.IsScalar() && sample.Scalar() == "grid") {
        } else if (sample.IsMap() && sample["random"]) {
            for (const auto& entry : sample) {
                const auto key = reader.key(entry.first, "sample");
                if (key && *key != "random" && *key != "seed")
                    reader.problem(entry.first, "sample: unknown key '" + *key +
                                                    "'; random sampling has random and seed");
            }
            sweep.randomRuns = reader.integer(sample["random"], "sample.random", 1);
            if (!sample["seed"]) {
                reader.problem(sample, "sample: random sampling needs an integer seed");
            } else if (const auto seed = reader.integer(sample["seed"], "sample.seed", 0)) {
                sweep.seed = static_cast<std::uint64_t>(*seed);
            }
        } else {
            reader.problem(sample, "sample: expected grid or {random: N, seed: S}");
        }
    }
    for (const SweepAxis& axis : sweep.vary) {
        if (axis.kind != SweepAxis::Kind::Range) continue;
        if (sweep.randomRuns && axis.countGiven)
            reader.problem(axis.rangePlace,
                           axis.parameter +
                               ": count belongs to a grid; random sampling draws from the range");
        if (!sweep.randomRuns && !axis.countGiven)
            reader.problem(axis.rangePlace,
                           axis.parameter + ": a range on a grid needs count (at least 1)");
    }
    if (root["keep"]) readKeep(reader, root["keep"], sweep.keep);
    if (!reader.problems().empty()) throw SweepError(reader.problems());
    return sweep;
}

}  // namespace weft::cli
