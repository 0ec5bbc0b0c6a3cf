#include "AnimationExportJob.h"

#include <weft/AnimationRecording.h>
#include <weft/SceneIO.h>
#include <weft/Simulation.h>

#include <cmath>

namespace weft::editor {

AnimationExportJob::AnimationExportJob(const Registry& registry, std::string sceneYaml,
                                       std::string sceneFile, AnimationExportSettings settings,
                                       QObject* parent)
    : QObject(parent),
      registry_(registry),
      sceneYaml_(std::move(sceneYaml)),
      sceneFile_(std::move(sceneFile)),
      settings_(std::move(settings)) {}

AnimationExportJob::~AnimationExportJob() {
    cancelled_ = true;
    if (thread_.joinable()) thread_.join();
}

void AnimationExportJob::start() {
    writer_ = makeAnimationWriter(settings_.path, settings_.options);
    thread_ = std::thread([this] { run(); });
}

void AnimationExportJob::run() {
    const QString path = QString::fromStdString(settings_.path.string());
    // A folder of OBJ files is written frame by frame; a file only at the end.
    const QString cancelled =
        exportFormatFor(settings_.path) == ExportFormat::ObjFrames
            ? tr("Export cancelled; the frames written so far stay in %1.").arg(path)
            : tr("Export cancelled; nothing was written.");
    try {
        Scene scene = parseScene(sceneYaml_, sceneFile_, registry_);
        Simulation simulation(scene);
        const double dt = simulation.timeStep();
        const auto lead = static_cast<long long>(std::ceil(settings_.startTime / dt - 1e-9));
        RecordingPlan plan;
        plan.steps = std::max(0LL, static_cast<long long>(std::ceil(
                                       (settings_.endTime - settings_.startTime) / dt - 1e-9)));
        plan.every = std::max(1LL, std::llround(1.0 / (settings_.options.frameRate * dt)));
        plan.withColliders = settings_.options.withColliders;
        const double total = double(std::max(1LL, lead + plan.steps));
        for (long long s = 1; s <= lead; ++s) {
            if (cancelled_) {
                Q_EMIT finished(false, cancelled);
                return;
            }
            simulation.step();
            if ((s & 63) == 0) Q_EMIT progressed(double(s) / total);
        }
        RecordingCallbacks callbacks;
        callbacks.progress = [&](long long s) {
            if ((s & 63) == 0) Q_EMIT progressed(double(lead + s) / total);
            return !cancelled_.load();
        };
        if (!recordAnimation(simulation, writer_.get(), plan, callbacks)) {
            Q_EMIT finished(false, cancelled);
            return;
        }
        Q_EMIT progressed(1.0);
        Q_EMIT finished(true, tr("Exported %1 frames to %2 (%3).")
                                  .arg(writer_->frames())
                                  .arg(path, exportFormatName(exportFormatFor(settings_.path))));
    } catch (const std::exception& e) {
        Q_EMIT finished(false,
                        tr("Export to %1 failed: %2").arg(path, QString::fromUtf8(e.what())));
    }
}

}  // namespace weft::editor
