#include "RunManifest.h"

#include "JsonWriter.h"

#include <weft/PluginApi.h>
#include <weft/Version.h>

#include <chrono>
#include <cstdio>
#include <ctime>

namespace weft::cli {

std::string utcNow() {
    const auto now = std::chrono::system_clock::now();
    const std::time_t seconds = std::chrono::system_clock::to_time_t(now);
    const long long millis =
        std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() %
        1000;
    std::tm utc{};
    gmtime_r(&seconds, &utc);
    char text[96];
    std::snprintf(text, sizeof text, "%04d-%02d-%02dT%02d:%02d:%02d.%03lldZ", utc.tm_year + 1900,
                  utc.tm_mon + 1, utc.tm_mday, utc.tm_hour, utc.tm_min, utc.tm_sec, millis);
    return text;
}

std::string manifestJson(const RunManifest& m) {
    JsonWriter json(true);
    json.beginObject();
    json.key("weft_manifest");
    json.value(static_cast<long long>(kManifestFormatVersion));
    json.key("sweep");
    json.beginObject();
    json.key("file");
    json.value(m.sweepFile);
    json.key("sha256");
    json.value(m.sweepSha256);
    json.key("runs");
    json.value(m.runCount);
    json.endObject();
    json.key("index");
    json.value(m.run.index);
    json.key("run");
    json.value(m.runName);
    json.key("parameters");
    json.beginObject();
    for (const SweepAssignment& a : m.run.assignments) {
        json.key(a.parameter);
        json.value(a.value);
    }
    json.endObject();
    // The types, so that a reader tells a vec3 (a summary's three columns) from an int list.
    json.key("parameter_types");
    json.beginObject();
    for (const SweepAssignment& a : m.run.assignments) {
        json.key(a.parameter);
        json.value(paramTypeName(a.type));
    }
    json.endObject();
    json.key("inputs");
    json.beginArray();
    for (const ManifestInput& input : m.inputs) {
        json.beginObject();
        json.key("role");
        json.value(input.role);
        json.key("path");
        json.value(input.path);
        json.key("sha256");
        if (input.sha256.empty())
            json.null();
        else
            json.value(input.sha256);
        json.endObject();
    }
    json.endArray();
    json.key("weft");
    json.beginObject();
    json.key("version");
    json.value(WEFT_VERSION_STRING);
    json.key("build_key");
    json.value(WEFT_BUILD_KEY_STRING);
    json.endObject();
    json.key("threads");
    json.value(static_cast<long long>(m.threads));
    json.key("planned_steps");
    json.value(m.plannedSteps);
    json.key("status");
    json.value(m.done() ? "done" : "failed");
    json.key("exit_code");
    json.value(static_cast<long long>(m.exitCode));
    json.key("message");
    json.value(m.message);
    json.key("figures");
    if (!m.figures) {
        json.null();
    } else {
        const RunFigures& f = *m.figures;
        json.beginObject();
        json.key("time");
        json.value(f.time);
        json.key("steps");
        json.value(f.steps);
        json.key("particles");
        json.value(static_cast<long long>(f.particles));
        json.key("springs");
        json.value(static_cast<long long>(f.springs));
        json.key("max_strain");
        json.value(f.stats.maxStrain);
        json.key("mean_abs_strain");
        json.value(f.stats.meanAbsStrain);
        json.key("torn_springs");
        json.value(static_cast<long long>(f.stats.tornSprings));
        json.key("kinetic_energy");
        json.value(f.stats.kineticEnergy);
        json.key("potential_energy");
        json.value(f.potentialEnergy);
        json.key("lowest_y");
        json.value(f.stats.lowestY);
        json.key("frames");
        json.value(static_cast<long long>(f.frames));
        json.endObject();
    }
    json.key("files");
    json.beginArray();
    for (const std::string& file : m.files) json.value(file);
    json.endArray();
    // Last: what differs from one execution to the next, so that the rest compares bit for bit.
    json.key("timing");
    json.beginObject();
    json.key("host");
    json.value(m.host);
    json.key("start");
    json.value(m.start);
    json.key("end");
    json.value(m.end);
    json.key("wall_s");
    json.value(m.wallSeconds);
    json.key("steps_per_second");
    json.value(m.figures && m.wallSeconds > 0 ? double(m.figures->steps) / m.wallSeconds : 0.0);
    json.endObject();
    json.endObject();
    return json.text() + "\n";
}

}  // namespace weft::cli
