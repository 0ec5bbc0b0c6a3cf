#include "VideoRecorder.h"

#include "SimulationController.h"
#include "Viewport.h"

#include <QDir>
#include <QImage>
#include <QProcess>
#include <QStandardPaths>

namespace weft::editor {

VideoRecorder::VideoRecorder(Viewport& viewport, SimulationController& controller, QObject* parent)
    : QObject(parent), viewport_(viewport), controller_(controller) {
    connect(&controller_, &SimulationController::frameReady, this, &VideoRecorder::onFrame,
            Qt::QueuedConnection);
}

VideoRecorder::~VideoRecorder() {
    if (ffmpeg_) {
        ffmpeg_->disconnect(this);
        ffmpeg_->waitForFinished(30000);
    }
}

QString VideoRecorder::ffmpegProgram() { return QStandardPaths::findExecutable("ffmpeg"); }

bool VideoRecorder::start(const QString& folder, double framesPerSecond, QString* error) {
    if (recording_) stop();
    QDir dir(folder);
    if (!dir.mkpath(QStringLiteral("."))) {
        if (error) *error = tr("Cannot create the folder %1").arg(folder);
        return false;
    }
    // Frames of an earlier recording would join this one's in the MP4.
    for (const QString& old : dir.entryList({QStringLiteral("frame_*.png")}, QDir::Files))
        dir.remove(old);
    folder_ = dir.absolutePath();
    fps_ = framesPerSecond > 0 ? framesPerSecond : 30.0;
    period_ = 1.0 / fps_;
    nextTime_ = controller_.frame().time;
    frames_ = 0;
    recording_ = true;
    return true;
}

void VideoRecorder::onFrame() {
    if (!recording_ || !controller_.isPlaying()) return;
    const double time = controller_.frame().time;
    if (time + 1e-9 < nextTime_) return;
    const QImage image = viewport_.grabFramebuffer();
    if (image.isNull()) return;
    const QString file = QDir(folder_).filePath(
        QStringLiteral("frame_%1.png").arg(frames_, 5, 10, QLatin1Char('0')));
    if (!image.save(file, "png")) return;
    ++frames_;
    // Whole periods past this frame: a slow frame drops frames rather than lagging behind.
    while (nextTime_ <= time + 1e-9) nextTime_ += period_;
}

void VideoRecorder::stop() {
    if (!recording_) return;
    recording_ = false;
    const QString frames = tr("%n frame(s) in %1", nullptr, frames_).arg(folder_);
    if (frames_ == 0) {
        Q_EMIT finished(tr("Nothing was recorded: the simulation did not run while recording."),
                        false);
        return;
    }
    const QString program = useFfmpeg_ ? ffmpegProgram() : QString();
    if (program.isEmpty()) {
        Q_EMIT finished(tr("Recorded %1 as PNG files. No MP4 was made: ffmpeg is not installed. "
                           "With ffmpeg, `ffmpeg -framerate %2 -i frame_%05d.png -pix_fmt yuv420p "
                           "video.mp4` in that folder makes one.")
                            .arg(frames)
                            .arg(fps_),
                        false);
        return;
    }
    const QString video = QDir(folder_).filePath(QStringLiteral("video.mp4"));
    ffmpeg_ = new QProcess(this);
    ffmpeg_->setWorkingDirectory(folder_);
    ffmpeg_->setProcessChannelMode(QProcess::MergedChannels);
    connect(ffmpeg_, &QProcess::finished, this,
            [this, frames, video](int code, QProcess::ExitStatus status) {
                const QString output = QString::fromLocal8Bit(ffmpeg_->readAll()).trimmed();
                ffmpeg_->deleteLater();
                ffmpeg_ = nullptr;
                if (status == QProcess::NormalExit && code == 0) {
                    Q_EMIT finished(tr("Recorded %1 and %2").arg(frames, video), true);
                } else {
                    Q_EMIT finished(
                        tr("Recorded %1 as PNG files; ffmpeg failed to make the MP4: %2")
                            .arg(frames, output.section('\n', -3)),
                        false);
                }
            });
    connect(ffmpeg_, &QProcess::errorOccurred, this, [this, frames](QProcess::ProcessError e) {
        if (e != QProcess::FailedToStart) return;
        ffmpeg_->deleteLater();
        ffmpeg_ = nullptr;
        Q_EMIT finished(tr("Recorded %1 as PNG files; ffmpeg could not be started.").arg(frames),
                        false);
    });
    // Even sizes, as H.264 in yuv420p needs.
    ffmpeg_->start(program,
                   {QStringLiteral("-y"), QStringLiteral("-loglevel"), QStringLiteral("error"),
                    QStringLiteral("-framerate"), QString::number(fps_), QStringLiteral("-i"),
                    QStringLiteral("frame_%05d.png"), QStringLiteral("-vf"),
                    QStringLiteral("pad=ceil(iw/2)*2:ceil(ih/2)*2"), QStringLiteral("-c:v"),
                    QStringLiteral("libx264"), QStringLiteral("-pix_fmt"),
                    QStringLiteral("yuv420p"), video});
}

}  // namespace weft::editor
