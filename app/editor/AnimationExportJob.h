#pragma once
// File > Export Animation's work: a copy of the scene simulated on a thread of its own and
// written through the framework's exporters (AnimationRecording.h), the same code as
// `weft run --export`, while the editor's own simulation and window go on. The copy is made
// from the scene's YAML text, so that nothing the job does touches the open scene.
//
// Export Cache… is the same job given the timeline's frames: they are written
// (writeSnapshots) without simulating them again, each restored into the copy so that the
// colliders' surfaces are those of that frame. A cache kept from time 0 gives the file
// `weft run --export` writes for the scene at the same frame rate.

#include <weft/AnimationExport.h>
#include <weft/Registry.h>
#include <weft/SimulationSnapshot.h>

#include <QObject>
#include <QString>

#include <atomic>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

namespace weft::editor {

struct AnimationExportSettings {
    std::filesystem::path path;  // the format comes from it (exportFormatFor)
    double startTime = 0;        // simulated seconds before the first exported frame
    double endTime = 2;          // simulated seconds at the last one
    ExportOptions options;       // frame rate, colliders
};

class AnimationExportJob : public QObject {
    Q_OBJECT
public:
    // `sceneYaml` and `sceneFile` as sceneToYaml and the document give them (the file anchors
    // the scene's relative paths: its mesh, its texture).
    AnimationExportJob(const Registry& registry, std::string sceneYaml, std::string sceneFile,
                       AnimationExportSettings settings, QObject* parent = nullptr);
    // Export Cache…: `frames` are consecutive steps of the scene's simulation; the settings'
    // range picks those between startTime and endTime, one every 1 / (frame rate · dt) steps.
    AnimationExportJob(const Registry& registry, std::string sceneYaml, std::string sceneFile,
                       std::vector<std::shared_ptr<const SimulationSnapshot>> frames,
                       AnimationExportSettings settings, QObject* parent = nullptr);
    ~AnimationExportJob() override;  // cancels and waits for the thread

    // Checks the path (throws ExportError, nothing started) and starts the thread.
    void start();
    // Asks the thread to stop after its current step; nothing is written then.
    void cancel() { cancelled_ = true; }

Q_SIGNALS:
    // From the job's thread, queued to the receiver's: the share done, 0 to 1.
    void progressed(double fraction);
    // Once: whether the file was written, and a sentence for the user.
    void finished(bool written, const QString& message);

private:
    void run();
    void simulateAndWrite();
    void writeCachedFrames();

    const Registry& registry_;
    std::string sceneYaml_;
    std::string sceneFile_;
    AnimationExportSettings settings_;
    std::vector<std::shared_ptr<const SimulationSnapshot>> frames_;
    bool fromCache_ = false;
    std::unique_ptr<AnimationWriter> writer_;
    std::atomic<bool> cancelled_{false};
    std::thread thread_;
};

}  // namespace weft::editor
