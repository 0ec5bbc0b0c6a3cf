#include "SceneAutosave.h"

#include "EditorDocument.h"

#include <weft/SceneIO.h>

#include <QCoreApplication>
#include <QDateTime>
#include <QSettings>
#include <QTimer>
#include <algorithm>
#include <cmath>
#include <exception>

namespace weft::editor {

namespace {
const char* kIntervalKey = "autosave/intervalSeconds";

int milliseconds(double seconds) { return static_cast<int>(std::lround(seconds * 1000)); }
}  // namespace

SceneAutosave::SceneAutosave(EditorDocument& document, const QString& folder, QObject* parent)
    : QObject(parent), document_(document), session_(folder) {
    timer_ = new QTimer(this);
    connect(timer_, &QTimer::timeout, this, [this] { writeIfChanged(); });
    // Structural edits may come several to one user action (a pin that adds the pins
    // component first): one write once they are all made, outside any lock.
    soon_ = new QTimer(this);
    soon_->setSingleShot(true);
    soon_->setInterval(0);
    connect(soon_, &QTimer::timeout, this, [this] { writeIfChanged(); });

    connect(&document_, &EditorDocument::sceneReplaced, this, &SceneAutosave::scheduleWrite);
    connect(&document_, &EditorDocument::componentsChanged, this, &SceneAutosave::scheduleWrite);
    connect(&document_, &EditorDocument::clothChanged, this, &SceneAutosave::scheduleWrite);
    // A change of the running state (pins, an action) comes without a parameter name; a
    // parameter's value, with its name, waits for the interval.
    connect(&document_, &EditorDocument::parameterChanged, this,
            [this](Component*, const QString& name) {
                if (name.isEmpty()) scheduleWrite();
            });
    setInterval(savedInterval());
    timer_->start();
}

bool SceneAutosave::setInterval(double seconds) {
    if (!std::isfinite(seconds)) return false;
    interval_ = std::clamp(seconds, kMinInterval, kMaxInterval);
    timer_->setInterval(milliseconds(interval_));
    return true;
}

double SceneAutosave::savedInterval() {
    bool ok = false;
    const double seconds = QSettings().value(kIntervalKey, kDefaultInterval).toDouble(&ok);
    if (!ok || !std::isfinite(seconds) || seconds < kMinInterval || seconds > kMaxInterval)
        return kDefaultInterval;
    return seconds;
}

void SceneAutosave::saveInterval(double seconds) { QSettings().setValue(kIntervalKey, seconds); }

void SceneAutosave::scheduleWrite() {
    if (!removed_) soon_->start();
}

std::optional<RecoveryRecord> SceneAutosave::currentRecord() const {
    if (!document_.hasScene()) return std::nullopt;
    RecoveryRecord record;
    record.pid = QCoreApplication::applicationPid();
    record.displayName = document_.displayName();
    record.filePath = document_.filePath();
    document_.controller().locked([&] {
        const Scene& scene = document_.scene();
        record.sceneYaml = sceneToYaml(scene);
        record.sceneName = QString::fromStdString(scene.name);
        record.baseFile = QString::fromStdString(scene.file.string());
        const Simulation& simulation = document_.controller().simulation();
        record.time = simulation.time();
        record.steps = simulation.steps();
    });
    return record;
}

bool SceneAutosave::writeIfChanged(QString* error) {
    if (removed_) return false;
    const auto fail = [&](const QString& message) {
        if (error) *error = message;
        if (message != lastFailure_) {
            lastFailure_ = message;
            Q_EMIT failed(message);
        }
        return false;
    };
    std::optional<RecoveryRecord> record;
    try {
        record = currentRecord();
    } catch (const std::exception& e) {  // a component's parameter that cannot be written
        return fail(QString("Autosave: %1").arg(QString::fromStdString(e.what())));
    }
    if (!record || (last_ && last_->sameContent(*record))) return false;
    QString why;
    if (!session_.lock(&why)) return fail(QString("Autosave: %1").arg(why));
    record->written = QDateTime::currentDateTimeUtc();
    if (!writeRecoveryFile(session_.recoveryPath(), *record, &why))
        return fail(QString("Autosave: %1").arg(why));
    last_ = std::move(record);
    lastFailure_.clear();
    ++writes_;
    Q_EMIT written(session_.recoveryPath());
    return true;
}

void SceneAutosave::remove() {
    removed_ = true;
    timer_->stop();
    soon_->stop();
    session_.remove();
}

}  // namespace weft::editor
