#include "CacheExportJob.h"

#include <weft/AnimationRecording.h>
#include <weft/SceneIO.h>
#include <weft/Simulation.h>

#include <cmath>

namespace weft::editor {

CacheExportJob::CacheExportJob(const Registry& registry, std::string sceneYaml,
                               std::string sceneFile,
                               std::vector<std::shared_ptr<const SimulationSnapshot>> frames,
                               AnimationExportSettings settings, QObject* parent)
    : QObject(parent),
      registry_(registry),
      sceneYaml_(std::move(sceneYaml)),
      sceneFile_(std::move(sceneFile)),
      frames_(std::move(frames)),
      settings_(std::move(settings)) {}

CacheExportJob::~CacheExportJob() {
    cancelled_ = true;
    if (thread_.joinable()) thread_.join();
}

void CacheExportJob::start() {
    writer_ = makeAnimationWriter(settings_.path, settings_.options);
    thread_ = std::thread([this] { run(); });
}

void CacheExportJob::run() {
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
