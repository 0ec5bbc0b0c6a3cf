#pragma once
// Autosave: the scene being edited, written to this editor's recovery file (RecoveryFile.h,
// RecoverySessions.h) so that a crash loses little of the work.
//
// It writes every interval (60 s by default, File > Autosave Interval…, kept in the settings
// as "autosave/intervalSeconds") and at once after a structural edit: a component added,
// removed, moved or switched on or off, the cloth changed, a pin or an action, a scene opened
// or made new. Those are the edits that take longest to make again; a parameter's value waits
// for the interval, so that dragging a slider does not write the file at every step of the
// drag. A write happens only when what the file holds changed since the last one (the scene's
// text, its file, the simulated time), and atomically: a failed or interrupted write leaves
// the previous file whole. The window removes the file on a clean exit (remove()), and so does
// the destructor.

#include "RecoveryFile.h"
#include "RecoverySessions.h"

#include <QObject>
#include <QString>
#include <optional>

class QTimer;

namespace weft::editor {

class EditorDocument;

class SceneAutosave : public QObject {
    Q_OBJECT
public:
    static constexpr double kDefaultInterval = 60;  // seconds
    // Short intervals are for tests and scripts (--autosave-interval); the settings' dialog
    // offers whole seconds.
    static constexpr double kMinInterval = 0.05, kMaxInterval = 24 * 3600;

    SceneAutosave(EditorDocument& document, const QString& folder, QObject* parent = nullptr);

    double interval() const { return interval_; }
    // Clamped to [kMinInterval, kMaxInterval]; a value that is not finite is refused (false).
    bool setInterval(double seconds);
    // The interval in the settings; the default when none, or one out of range, is kept.
    static double savedInterval();
    static void saveInterval(double seconds);

    QString recoveryPath() const { return session_.recoveryPath(); }
    QString folder() const { return session_.folder(); }

    // Writes the recovery file now if what it would hold changed since the last write.
    // Returns whether it wrote; on failure, false with *error (and failed() sent once per
    // distinct reason). Does nothing without a scene, or after remove().
    bool writeIfChanged(QString* error = nullptr);
    // Writes so far: to tell a write from none.
    int writeCount() const { return writes_; }
    // The record that writeIfChanged() would write now; nullopt without a scene.
    std::optional<RecoveryRecord> currentRecord() const;

    // A clean exit: the file and its lock go, and nothing is written any more.
    void remove();

Q_SIGNALS:
    void written(const QString& path);
    void failed(const QString& message);

private:
    void scheduleWrite();  // after a structural edit: once the event loop runs again

    EditorDocument& document_;
    RecoverySession session_;
    QTimer* timer_ = nullptr;
    QTimer* soon_ = nullptr;
    double interval_ = kDefaultInterval;
    std::optional<RecoveryRecord> last_;  // as last written
    QString lastFailure_;
    int writes_ = 0;
    bool removed_ = false;
};

}  // namespace weft::editor
