#pragma once
// File > Record Video: while the simulation runs, the viewport's image every 1 / fps seconds
// of simulated time, as a numbered PNG sequence (frame_00000.png, ...) in a folder; when the
// recording stops, ffmpeg (where it is installed) makes video.mp4 of them in the same folder.
// Without ffmpeg the frames stay, and finished() says plainly that no MP4 was made and how to
// make one.

#include <QObject>
#include <QString>

class QProcess;

namespace weft::editor {

class SimulationController;
class Viewport;

class VideoRecorder : public QObject {
    Q_OBJECT
public:
    VideoRecorder(Viewport& viewport, SimulationController& controller, QObject* parent = nullptr);
    ~VideoRecorder() override;

    // Starts recording into `folder` (created if needed). False with *error when the folder
    // cannot be written.
    bool start(const QString& folder, double framesPerSecond = 30.0, QString* error = nullptr);
    // Stops; encodes the MP4 when ffmpeg is found (finished() follows, at once without it).
    void stop();
    bool isRecording() const { return recording_; }
    int frameCount() const { return frames_; }
    QString folder() const { return folder_; }
    // The ffmpeg program on PATH; empty where it is not installed.
    static QString ffmpegProgram();
    // Set before stop() to leave ffmpeg out even where it is installed (tests).
    void setUseFfmpeg(bool use) { useFfmpeg_ = use; }

Q_SIGNALS:
    // What was written: the frames, and the MP4 or why there is none.
    void finished(const QString& message, bool videoWritten);

private:
    void onFrame();

    Viewport& viewport_;
    SimulationController& controller_;
    QString folder_;
    double period_ = 1.0 / 30.0;
    double fps_ = 30.0;
    double nextTime_ = 0;
    int frames_ = 0;
    bool recording_ = false;
    bool useFfmpeg_ = true;
    QProcess* ffmpeg_ = nullptr;
};

}  // namespace weft::editor
