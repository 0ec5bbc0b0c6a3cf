#pragma once
// DIR/summary.csv: one row per run of a sweep, its parameters and final figures, read from
// the runs' manifests alone, so that the local sweep and `weft sweep --collect DIR` after a
// cluster's array write the same file for the same manifests.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace weft::cli {

// What a folder's manifests say about their sweep.
struct ManifestScan {
    std::vector<std::filesystem::path> manifests;  // every run_*/manifest.json, by name
    std::optional<std::string> foreignManifest;    // one of another sweep (sha256 differs)
};
ManifestScan scanManifests(const std::filesystem::path& out, const std::string& sweepSha256);

struct SweepTally {
    long long runs = 0, done = 0, failed = 0, missing = 0;
    std::vector<std::string> failures;  // "run_00003: message", the first few
};

// Writes out/summary.csv atomically from the manifests there; throws std::runtime_error when
// the folder holds none (naming it) or cannot take the file.
SweepTally writeSummary(const std::filesystem::path& out);

// Whether the run's manifest says done, for this sweep, with inputs that still hash the same:
// --resume skips such a run.
bool manifestSaysDone(const std::filesystem::path& manifest, const std::string& sweepSha256,
                      const std::filesystem::path& sweepFolder);

}  // namespace weft::cli
