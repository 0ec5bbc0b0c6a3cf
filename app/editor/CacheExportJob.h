#pragma once
// Export Cache…: the timeline's frames written through the framework's exporters
// (writeSnapshots in AnimationRecording.h) without simulating them again, on a thread of its
// own. Each frame is restored into a simulation of a copy of the scene, made from its YAML
// text, so that the colliders' surfaces are those of that frame; the open scene is never
// touched. A cache kept from time 0 gives the file `weft run --export` writes for the scene
// at the same frame rate.

#include "AnimationExportJob.h"

#include <weft/SimulationSnapshot.h>

#include <QObject>
#include <QString>

#include <atomic>
#include <memory>
#include <thread>
#include <vector>

namespace weft::editor {

class CacheExportJob : public QObject {
    Q_OBJECT
public:
    // `frames`: consecutive steps of the scene's simulation; the settings' range picks the
    // frames between startTime and endTime, one every 1 / (frame rate · dt) steps.
    CacheExportJob(const Registry& registry, std::string sceneYaml, std::string sceneFile,
                   std::vector<std::shared_ptr<const SimulationSnapshot>> frames,
                   AnimationExportSettings settings, QObject* parent = nullptr);
    ~CacheExportJob() override;

    // Checks the path (throws ExportError, nothing started) and starts the thread.
    void start();
    void cancel() { cancelled_ = true; }

Q_SIGNALS:
    void progressed(double fraction);
    void finished(bool written, const QString& message);

private:
    void run();

    const Registry& registry_;
    std::string sceneYaml_, sceneFile_;
    std::vector<std::shared_ptr<const SimulationSnapshot>> frames_;
    AnimationExportSettings settings_;
    std::unique_ptr<AnimationWriter> writer_;
    std::atomic<bool> cancelled_{false};
    std::thread thread_;
};

}  // namespace weft::editor
