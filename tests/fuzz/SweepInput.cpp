#include "SweepInput.h"

#include "DataFolder.h"
#include "FuzzFinding.h"
#include "SweepFile.h"
#include "SweepPlan.h"

#include <weft/SceneIO.h>

#include <string>
#include <utility>

namespace weft::fuzz {

InputResult runSweepInput(std::string_view bytes, const Registry& registry,
                          const std::filesystem::path& sweepFolder,
                          const std::filesystem::path& readableFolder) {
    cli::SweepFile sweep;
    try {
        sweep = cli::parseSweepFile(std::string(bytes), sweepFolder / "fuzz_sweep.yaml");
    } catch (const cli::SweepError& e) {
        if (e.diagnostics().empty()) throw FuzzFinding("a SweepError without a diagnostic");
        return {InputOutcome::Refused, e.what()};
    } catch (const std::exception& e) {
        throwUndocumented("parseSweepFile", e);
    }
    if (!isInsideFolder(sweep.scene, sweepFolder, readableFolder))
        return {InputOutcome::Skipped, "base scene outside the readable folder: " +
                                           sweep.scene.string()};

    Scene scene;
    cli::SweepPlan plan;
    try {
        scene = loadScene(sweep.scene, registry);
        plan = cli::planSweep(std::move(sweep), scene, false);
    } catch (const SceneError& e) {
        return {InputOutcome::Refused, e.what()};
    } catch (const cli::SweepError& e) {
        if (e.diagnostics().empty()) throw FuzzFinding("a SweepError without a diagnostic");
        return {InputOutcome::Refused, e.what()};
    } catch (const std::exception& e) {
        throwUndocumented("loading the base scene or planning the sweep", e);
    }

    for (const long long index : {0LL, plan.runCount - 1}) {
        if (index < 0) continue;
        try {
            for (const cli::SweepAssignment& assignment : plan.run(index).assignments)
                cli::applyAssignment(scene, assignment);
        } catch (const std::exception& e) {
            throw FuzzFinding("run " + std::to_string(index) +
                              ": the scene refuses a value that planSweep accepted: " + e.what());
        }
    }
    return {InputOutcome::Loaded, {}};
}

}  // namespace weft::fuzz
