#pragma once
// Whose recovery file is whose, so that two editors running at once never offer or delete
// each other's.
//
// Each editor process is one session, with two files in the recovery folder:
// `<pid>-<token>.json`, the recovery file (RecoveryFile.h), and `<pid>-<token>.lock`, which
// the process holds locked (flock) for as long as it runs. The kernel lets go of the lock
// when the process ends, however it ends (SIGKILL and a crash included), so a recovery file
// whose lock another process can take is an orphan: its editor ended without removing it.
// A running editor's lock cannot be taken, so its file is never offered elsewhere. A pid may
// come back as another process's; a lock does not, which is why the pid only names the file.

#include <QString>
#include <vector>

namespace weft::editor {

// The folder of recovery files: QStandardPaths::AppDataLocation's `recovery` (on Linux
// $XDG_DATA_HOME/Weft/weft-editor/recovery, by default ~/.local/share/...).
QString defaultRecoveryFolder();

// This process's session. Nothing exists on disk until lock(); the destructor removes both
// files, as a clean exit does.
class RecoverySession {
public:
    explicit RecoverySession(QString folder);
    ~RecoverySession();
    RecoverySession(const RecoverySession&) = delete;
    RecoverySession& operator=(const RecoverySession&) = delete;

    QString folder() const { return folder_; }
    QString recoveryPath() const;  // <folder>/<pid>-<token>.json
    // Creates the folder and the lock file and takes the lock, once; false with *error when
    // the folder cannot be written.
    bool lock(QString* error);
    bool isLocked() const { return lockFd_ >= 0; }
    // Removes the recovery file, then the lock file, and lets go of the lock: a clean end.
    void remove();

private:
    QString folder_;
    QString id_;
    int lockFd_ = -1;
};

// The recovery file of a session whose editor is gone. Its lock is held while this lives, so
// that another editor starting meanwhile does not offer it too; destroying it lets go and
// keeps the file (Later). Move only.
class OrphanedRecovery {
public:
    OrphanedRecovery(QString path, int lockFd);
    OrphanedRecovery(OrphanedRecovery&& other) noexcept;
    OrphanedRecovery& operator=(OrphanedRecovery&& other) noexcept;
    ~OrphanedRecovery();

    QString path() const { return path_; }
    // Deletes the recovery file and its lock file (Discard, or a scene recovered).
    void discard();

private:
    void release();

    QString path_;
    int lockFd_ = -1;
};

// The orphaned recovery files of `folder`, the most recently written first. Lock files left
// without a recovery file (an editor gone between the two) are removed on the way.
std::vector<OrphanedRecovery> findOrphanedRecoveries(const QString& folder);

}  // namespace weft::editor
