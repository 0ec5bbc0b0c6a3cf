#pragma once
// The runs of a sweep: its file's parameters checked against the base scene (each names a
// component's parameter, each value fits it), then expanded into the grid or the random
// sample, in a fixed order, so that the run of an index is the same wherever it is computed
// (the local sweep, `--index` on a cluster, `--commands`).

#include "SweepFile.h"

#include <weft/Parameter.h>
#include <weft/Scene.h>

#include <string>
#include <utility>
#include <vector>

namespace weft::cli {

// Above this many runs a sweep needs --force: a typo in a count should not fill a disk.
inline constexpr long long kMaxRunsWithoutForce = 100'000;

struct SweepAssignment {
    std::string parameter;  // NAME.PARAM
    ParamValue value;       // checked against the parameter
    ParamType type = ParamType::Real;
};

struct SweepRun {
    long long index = 0;
    std::vector<SweepAssignment> assignments;  // the combination's, then vary's, in file order
};

struct SweepPlan {
    SweepFile file;
    long long runCount = 0;
    // The run of an index (0 <= index < runCount).
    SweepRun run(long long index) const;

    // Internal: the typed values of each axis and combination.
    struct Axis {
        std::string parameter;
        ParamSpec spec;
        std::size_t source = 0;          // into file.vary
        std::vector<ParamValue> values;  // a list, or a range's points on a grid
    };
    std::vector<Axis> axes;
    std::vector<std::vector<SweepAssignment>> combinations;
};

// Checks the sweep's parameters against the scene and counts its runs; throws SweepError
// with file:line for an unknown parameter, a value it refuses, or (without `force`) more than
// kMaxRunsWithoutForce runs.
SweepPlan planSweep(SweepFile file, const Scene& scene, bool force);

// The name of a run's folder: run_00042 (five digits, more for a sweep that needs them).
std::string runFolderName(long long index, long long runCount);

// A value in the `--set` grammar: what `--commands` writes and the summary shows.
std::string valueText(const ParamValue& value);

// The spec of NAME.PARAM in the scene (`enabled` for any component), or nullptr and a message.
const ParamSpec* findParameter(const Scene& scene, const std::string& parameter,
                               std::string* message);

// Sets the assignment on the scene (`NAME.enabled` switches a component on or off).
void applyAssignment(Scene& scene, const SweepAssignment& assignment);

}  // namespace weft::cli
