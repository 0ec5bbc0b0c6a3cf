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

AnimationExportJob::AnimationExportJob(const Registry& registry, std::string sceneYaml,
                                       std::string sceneFile,
                                       std::vector<std::shared_ptr<const SimulationSnapshot>> frames,
                                       AnimationExportSettings settings, QObject* parent)
    : AnimationExportJob(registry, std::move(sceneYaml), std::move(sceneFile),
                         std::move(settings), parent) {
    frames_ = std::move(frames);
    fromCache_ = true;
}

AnimationExportJob::~AnimationExportJob() {
    cancelled_ = true;
    if (thread_.joinable()) thread_.join();
}

void AnimationExportJob::start() {
    writer_ = makeAnimationWriter(settings_.path, settings_.options);
    thread_ = std::thread([this] { run(); });
}

void AnimationExportJob::run() {
    if (fromCache_)
        writeCachedFrames();
    else
        simulateAndWrite();
}

void AnimationExportJob::simulateAndWrite() {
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

void AnimationExportJob::writeCachedFrames() {
    const QString path = QString::fromStdString(settings_.path.string());
    try {
        Scene scene = parseScene(sceneYaml_, sceneFile_, registry_);
        Simulation simulation(scene);
        const double dt = simulation.timeStep();
        std::vector<std::shared_ptr<const SimulationSnapshot>> range;
        for (const auto& frame : frames_)
            if (frame && frame->time + 0.5 * dt >= settings_.startTime &&
                frame->time <= settings_.endTime + 0.5 * dt)
                range.push_back(frame);
        if (range.empty()) {
            Q_EMIT finished(false, tr("The cache has no frames between %1 s and %2 s.")
                                       .arg(settings_.startTime)
                                       .arg(settings_.endTime));
            return;
        }
        const long long every =
            std::max(1LL, std::llround(1.0 / (settings_.options.frameRate * dt)));
        const double total = double(range.size());
        const bool written = writeSnapshots(simulation, range, *writer_, every,
                                            settings_.options.withColliders, [&](long long done) {
                                                Q_EMIT progressed(double(done) / total);
                                                return !cancelled_.load();
                                            });
        if (!written) {
            Q_EMIT finished(false, tr("Export cancelled; nothing was written."));
            return;
        }
        Q_EMIT progressed(1.0);
        Q_EMIT finished(true, tr("Exported %1 cached frames to %2 (%3).")
                                  .arg(writer_->frames())
                                  .arg(path, exportFormatName(exportFormatFor(settings_.path))));
    } catch (const std::exception& e) {
        Q_EMIT finished(false,
                        tr("Export to %1 failed: %2").arg(path, QString::fromUtf8(e.what())));
    }
}

}  // namespace weft::editor
