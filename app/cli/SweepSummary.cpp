#include "SweepSummary.h"

#include "Sha256.h"

#include <weft/AtomicFile.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <map>
#include <stdexcept>

namespace weft::cli {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

std::optional<Json> readJson(const fs::path& file) {
    std::ifstream in(file);
    if (!in) return std::nullopt;
    try {
        return Json::parse(in);
    } catch (const Json::exception&) {
        return std::nullopt;
    }
}

bool isRunFolder(const fs::path& path) {
    const std::string name = path.filename().string();
    return name.rfind("run_", 0) == 0 && name.size() > 4 &&
           name.find_first_not_of("0123456789", 4) == std::string::npos;
}

std::string csvField(const std::string& text) {
    if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
    std::string quoted = "\"";
    for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    return quoted + "\"";
}

// A JSON value as one cell: numbers as the manifest's JSON writes them back (the shortest
// text that reads as the same double), strings as they are, lists with spaces.
std::string cell(const Json& value) {
    if (value.is_null()) return "";
    if (value.is_string()) return value.get<std::string>();
    if (value.is_array()) {
        std::string text;
        for (const Json& item : value) text += (text.empty() ? "" : " ") + cell(item);
        return text;
    }
    return value.dump();
}

const char* kFigures[] = {"time",         "steps",          "particles",
                          "springs",      "max_strain",     "mean_abs_strain",
                          "torn_springs", "kinetic_energy", "potential_energy",
                          "lowest_y",     "frames"};

}  // namespace

ManifestScan scanManifests(const fs::path& out, const std::string& sweepSha256) {
    ManifestScan scan;
    std::error_code error;
    if (!fs::is_directory(out, error)) return scan;
    for (const auto& entry : fs::directory_iterator(out, error)) {
        if (!entry.is_directory() || !isRunFolder(entry.path())) continue;
        const fs::path manifest = entry.path() / "manifest.json";
        if (!fs::exists(manifest)) continue;
        scan.manifests.push_back(manifest);
        const auto json = readJson(manifest);
        const bool ours =
            json && json->contains("sweep") && (*json)["sweep"].value("sha256", "") == sweepSha256;
        if (!ours && !scan.foreignManifest) scan.foreignManifest = manifest.string();
    }
    std::sort(scan.manifests.begin(), scan.manifests.end());
    return scan;
}

bool manifestSaysDone(const fs::path& manifest, const std::string& sweepSha256,
                      const fs::path& sweepFolder) {
    const auto json = readJson(manifest);
    if (!json || json->value("status", "") != "done") return false;
    if ((*json)["sweep"].value("sha256", "") != sweepSha256) return false;
    for (const Json& input : (*json)["inputs"]) {
        const fs::path path(input.value("path", ""));
        const auto now = sha256OfFile(path.is_absolute() ? path : sweepFolder / path);
        if (!now || !input["sha256"].is_string() || *now != input["sha256"].get<std::string>())
            return false;
    }
    return true;
}

SweepTally writeSummary(const fs::path& out) {
    std::map<long long, Json> runs;
    long long runCount = 0;
    std::error_code error;
    if (fs::is_directory(out, error))
        for (const auto& entry : fs::directory_iterator(out, error)) {
            if (!entry.is_directory() || !isRunFolder(entry.path())) continue;
            auto json = readJson(entry.path() / "manifest.json");
            if (!json || !json->contains("index")) continue;
            runCount = std::max(runCount, (*json)["sweep"].value("runs", 0LL));
            const long long index = (*json)["index"].get<long long>();
            runs[index] = std::move(*json);
        }
    if (runs.empty()) throw std::runtime_error(out.string() + ": no run's manifest.json here");

    // The parameters' columns in the order the runs first name them; a vec3 takes three.
    std::vector<std::pair<std::string, std::size_t>> parameters;  // name, components
    for (const auto& [index, json] : runs)
        for (const auto& [name, value] : json["parameters"].items()) {
            const bool known = std::any_of(parameters.begin(), parameters.end(),
                                           [&](const auto& p) { return p.first == name; });
            const bool vec3 = json.contains("parameter_types") &&
                              json["parameter_types"].value(name, "") == "vec3";
            if (!known) parameters.emplace_back(name, vec3 && value.size() == 3 ? 3 : 1);
        }
    std::string csv = "index,run,status,exit_code";
    for (const auto& [name, width] : parameters) {
        if (width == 3)
            for (const char* axis : {".x", ".y", ".z"}) csv += "," + csvField(name + axis);
        else
            csv += "," + csvField(name);
    }
    for (const char* figure : kFigures) csv += std::string(",") + figure;
    csv += ",message\n";

    SweepTally tally;
    tally.runs = runCount;
    for (long long index = 0; index < runCount; ++index) {
        const auto found = runs.find(index);
        if (found == runs.end()) {
            ++tally.missing;
            csv += std::to_string(index) + ",,missing,";
            for (const auto& [name, width] : parameters) csv += std::string(width, ',');
            for (std::size_t k = 0; k < std::size(kFigures); ++k) csv += ",";
            csv += ",no manifest\n";
            continue;
        }
        const Json& json = found->second;
        const std::string status = json.value("status", "");
        if (status == "done") {
            ++tally.done;
        } else {
            ++tally.failed;
            if (tally.failures.size() < 5)
                tally.failures.push_back(json.value("run", "") + ": " + json.value("message", ""));
        }
        csv += std::to_string(index) + "," + json.value("run", "") + "," + status + "," +
               cell(json["exit_code"]);
        const Json& values = json["parameters"];
        for (const auto& [name, width] : parameters) {
            const bool has = values.contains(name);
            if (width == 3)
                for (std::size_t k = 0; k < 3; ++k) csv += "," + (has ? cell(values[name][k]) : "");
            else
                csv += "," + csvField(has ? cell(values[name]) : "");
        }
        const Json& figures = json["figures"];
        for (const char* figure : kFigures)
            csv += "," +
                   (figures.is_object() && figures.contains(figure) ? cell(figures[figure]) : "");
        csv += "," + csvField(json.value("message", "")) + "\n";
    }
    writeFileAtomically(out / "summary.csv", csv);
    return tally;
}

}  // namespace weft::cli
