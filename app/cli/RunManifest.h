#pragma once
// manifest.json, one per run of a sweep: what ran (parameters, the input files' SHA-256,
// Weft's version and build key, threads), when and how long, how it ended, the figures
// `weft run` prints, the files written. The fields are listed in docs/sweeps.md.

#include "RunExecution.h"
#include "SweepPlan.h"

#include <optional>
#include <string>
#include <vector>

namespace weft::cli {

inline constexpr int kManifestFormatVersion = 1;

struct ManifestInput {
    std::string role;    // "sweep", "scene", "cloth.mesh", "cloth.texture", NAME.PARAM
    std::string path;    // relative to the sweep file's folder when below it
    std::string sha256;  // empty when the file could not be read
};

struct RunManifest {
    std::string sweepFile;    // as given
    std::string sweepSha256;  // the sweep's identity
    long long runCount = 0;
    SweepRun run;
    std::string runName;  // run_00042
    std::vector<ManifestInput> inputs;
    int threads = 1;
    long long plannedSteps = 0;
    std::string host;
    std::string start, end;  // UTC, ISO 8601
    double wallSeconds = 0;
    int exitCode = 0;  // as `weft run` would exit
    std::string message;
    std::optional<RunFigures> figures;  // when the run is done
    std::vector<std::string> files;     // written, relative to the run's folder
    bool done() const { return exitCode == 0; }
};

std::string manifestJson(const RunManifest& manifest);

// Now, as ISO 8601 UTC with milliseconds: 2026-01-31T12:00:00.123Z.
std::string utcNow();

}  // namespace weft::cli
