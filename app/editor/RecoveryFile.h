#pragma once
// The recovery file: what the editor keeps of the scene being edited so that a crash loses
// at most a few seconds of work (SceneAutosave.h writes it, MainWindow::offerRecovery reads
// it at the next start).
//
// One JSON file holds everything the Recover Scene dialog shows and what Recover needs: the
// scene as Save writes it (sceneToYaml: the cloth, every component with all its parameters,
// the pins among them, the events), the scene's name, the file it was opened from or saved
// to (empty while untitled), the file its relative paths resolve against, and the simulated
// time and step count when it was written. Not the frame cache: Recover simulates again to
// that time. One file rather than the YAML and a sidecar, so that one atomic rename writes
// both together.

#include <QDateTime>
#include <QString>
#include <cstdint>
#include <optional>
#include <string>

namespace weft::editor {

struct RecoveryRecord {
    QDateTime written;    // when the file was written (UTC)
    qint64 pid = 0;       // the editor process that wrote it
    QString sceneName;    // the scene's `name:`
    QString displayName;  // what the window's title said: the file name, or "Untitled"
    QString filePath;     // the scene's own file, empty while untitled: Save goes there
    // The file the scene's relative paths (mesh, texture) resolve against: the scene's file,
    // a preset's file for an untitled scene made from it.
    QString baseFile;
    double time = 0;         // simulated seconds
    std::int64_t steps = 0;  // steps simulated to that time
    std::string sceneYaml;   // sceneToYaml of the scene

    // Everything but `written` and `pid` is the same: nothing to write again.
    bool sameContent(const RecoveryRecord& other) const;
};

// The current format (`"weft_recovery": 1`).
inline constexpr int kRecoveryFormatVersion = 1;

QByteArray recoveryJson(const RecoveryRecord& record);
// The record of a file's text; nullopt with *error saying what is wrong (not JSON, another
// format version, a field missing or of the wrong type).
std::optional<RecoveryRecord> parseRecoveryJson(const QByteArray& json, QString* error);

// Writes the record to `path` atomically (writeFileAtomically): a failure leaves the old file
// whole. False with *error naming the file and the reason.
bool writeRecoveryFile(const QString& path, const RecoveryRecord& record, QString* error);
// Reads a recovery file; nullopt with *error naming the file and the reason.
std::optional<RecoveryRecord> readRecoveryFile(const QString& path, QString* error);

}  // namespace weft::editor
