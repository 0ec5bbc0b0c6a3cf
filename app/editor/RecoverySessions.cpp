#include "RecoverySessions.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QRandomGenerator>
#include <QStandardPaths>
#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>
#include <utility>

namespace weft::editor {

namespace {

QString lockPathOf(const QString& recoveryPath) {
    return recoveryPath.chopped(QStringLiteral(".json").size()) + QStringLiteral(".lock");
}

// Opens (creating) a lock file and takes its lock without waiting: the descriptor, or -1
// when another process holds it or the file cannot be opened. Close-on-exec, so that a
// program the editor starts (ffmpeg) never holds the lock past the editor. Another process
// may remove the file between the open and the lock (it found it without a recovery file);
// a lock on a file no longer at the path guards nothing, so the path is tried again.
int tryLock(const QString& path) {
    const QByteArray name = QFile::encodeName(path);
    for (int attempt = 0; attempt < 8; ++attempt) {
        const int fd = ::open(name.constData(), O_RDWR | O_CREAT | O_CLOEXEC, 0600);
        if (fd < 0) return -1;
        if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
            ::close(fd);
            return -1;
        }
        struct stat held {
        }, atPath{};
        if (::fstat(fd, &held) == 0 && ::stat(name.constData(), &atPath) == 0 &&
            held.st_dev == atPath.st_dev && held.st_ino == atPath.st_ino)
            return fd;
        ::close(fd);
    }
    return -1;
}

}  // namespace

QString defaultRecoveryFolder() {
    return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
        .filePath("recovery");
}

RecoverySession::RecoverySession(QString folder) : folder_(std::move(folder)) {
    // The pid for a reader, the token so that a later process with the same pid has files
    // of its own.
    id_ = QString("%1-%2")
              .arg(QCoreApplication::applicationPid())
              .arg(QRandomGenerator::global()->generate(), 8, 16, QLatin1Char('0'));
}

RecoverySession::~RecoverySession() { remove(); }

QString RecoverySession::recoveryPath() const { return QDir(folder_).filePath(id_ + ".json"); }

bool RecoverySession::lock(QString* error) {
    if (lockFd_ >= 0) return true;
    if (!QDir().mkpath(folder_)) {
        if (error) *error = QString("cannot create the recovery folder %1").arg(folder_);
        return false;
    }
    const QString lockPath = lockPathOf(recoveryPath());
    lockFd_ = tryLock(lockPath);
    if (lockFd_ < 0 && error)
        *error = QString("cannot lock %1: %2")
                     .arg(lockPath, QString::fromLocal8Bit(std::strerror(errno)));
    return lockFd_ >= 0;
}

void RecoverySession::remove() {
    if (lockFd_ < 0) return;
    // The recovery file first: while it exists, its lock must be held or it is an orphan.
    QFile::remove(recoveryPath());
    QFile::remove(lockPathOf(recoveryPath()));
    ::close(lockFd_);
    lockFd_ = -1;
}

OrphanedRecovery::OrphanedRecovery(QString path, int lockFd)
    : path_(std::move(path)), lockFd_(lockFd) {}

OrphanedRecovery::OrphanedRecovery(OrphanedRecovery&& other) noexcept
    : path_(std::move(other.path_)), lockFd_(std::exchange(other.lockFd_, -1)) {}

OrphanedRecovery& OrphanedRecovery::operator=(OrphanedRecovery&& other) noexcept {
    if (this != &other) {
        release();
        path_ = std::move(other.path_);
        lockFd_ = std::exchange(other.lockFd_, -1);
    }
    return *this;
}

OrphanedRecovery::~OrphanedRecovery() { release(); }

void OrphanedRecovery::release() {
    if (lockFd_ >= 0) ::close(lockFd_);
    lockFd_ = -1;
}

void OrphanedRecovery::discard() {
    QFile::remove(path_);
    QFile::remove(lockPathOf(path_));
    release();
}

std::vector<OrphanedRecovery> findOrphanedRecoveries(const QString& folder) {
    const QDir dir(folder);
    std::vector<std::pair<QFileInfo, int>> found;
    for (const QFileInfo& file : dir.entryInfoList({"*.json"}, QDir::Files)) {
        const QString lockPath = lockPathOf(file.absoluteFilePath());
        const int fd = tryLock(lockPath);
        if (fd < 0) continue;                               // its editor runs
        if (!QFileInfo::exists(file.absoluteFilePath())) {  // its editor ended cleanly meanwhile;
                                                            // the lock is ours alone
            QFile::remove(lockPath);
            ::close(fd);
            continue;
        }
        found.emplace_back(file, fd);
    }
    for (const QFileInfo& lock : dir.entryInfoList({"*.lock"}, QDir::Files)) {
        const QString recovery = lock.absoluteFilePath().chopped(5) + ".json";
        if (QFileInfo::exists(recovery)) continue;
        if (const int fd = tryLock(lock.absoluteFilePath()); fd >= 0) {
            QFile::remove(lock.absoluteFilePath());
            ::close(fd);
        }
    }
    std::stable_sort(found.begin(), found.end(), [](const auto& a, const auto& b) {
        return a.first.lastModified() > b.first.lastModified();
    });
    std::vector<OrphanedRecovery> orphans;
    for (auto& [file, fd] : found) orphans.emplace_back(file.absoluteFilePath(), fd);
    return orphans;
}

}  // namespace weft::editor
