#include "PluginWatcher.h"

#include "EditorDocument.h"

#include <QFileInfo>
#include <algorithm>
#include <utility>

namespace weft::editor {

namespace {
QString absolute(const QString& file) { return QFileInfo(file).absoluteFilePath(); }
QString folderOf(const QString& file) { return QFileInfo(file).absolutePath(); }
}  // namespace

PluginWatcher::PluginWatcher(EditorDocument& document, QObject* parent)
    : QObject(parent), document_(document) {
    settle_.setSingleShot(true);
    settle_.setInterval(kSettleMs);
    connect(&settle_, &QTimer::timeout, this, &PluginWatcher::reloadSettled);
    connect(&watcher_, &QFileSystemWatcher::fileChanged, this, &PluginWatcher::onFileChanged);
    connect(&watcher_, &QFileSystemWatcher::directoryChanged, this,
            &PluginWatcher::onFolderChanged);
}

PluginWatcher::Stamp PluginWatcher::stampOf(const QString& file) {
    const QFileInfo info(file);
    if (!info.exists()) return {};
    return {info.size(), info.lastModified()};
}

void PluginWatcher::setWatched(const QString& file, bool on) {
    const QString path = absolute(file);
    if (on == files_.contains(path)) return;
    const QString folder = folderOf(path);
    if (on) {
        files_.insert(path, stampOf(path));
        watcher_.addPath(path);
        if (!watcher_.directories().contains(folder)) watcher_.addPath(folder);
        return;
    }
    files_.remove(path);
    pending_.remove(path);
    watcher_.removePath(path);
    const QStringList rest = files_.keys();
    const bool folderStillNeeded = std::any_of(rest.begin(), rest.end(), [&](const QString& other) {
        return folderOf(other) == folder;
    });
    if (!folderStillNeeded) watcher_.removePath(folder);
}

bool PluginWatcher::isWatched(const QString& file) const { return files_.contains(absolute(file)); }

QStringList PluginWatcher::watchedFiles() const { return files_.keys(); }

void PluginWatcher::onFileChanged(const QString& file) {
    if (!files_.contains(file)) return;
    pending_.insert(file);
    settle_.start();
}

void PluginWatcher::onFolderChanged(const QString& folder) {
    // Something in the folder changed: a watched file that was replaced or is being written.
    for (auto it = files_.cbegin(); it != files_.cend(); ++it) {
        if (folderOf(it.key()) != folder || stampOf(it.key()) == it.value()) continue;
        pending_.insert(it.key());
        settle_.start();
    }
}

void PluginWatcher::reloadSettled() {
    const QSet<QString> due = std::exchange(pending_, {});
    for (const QString& file : due) {
        if (!files_.contains(file)) continue;
        // A replaced file is a new one to the watcher, and a file being rewritten may be
        // missing for a moment: watch it again (its folder's next change catches it).
        if (QFileInfo::exists(file) && !watcher_.files().contains(file)) watcher_.addPath(file);
        const Stamp now = stampOf(file);
        if (now.size < 0 || now == files_.value(file)) continue;
        files_[file] = now;
        const PluginReloadReport report = document_.reloadPlugin(file);
        Q_EMIT reloaded(file, report);
    }
}

}  // namespace weft::editor
