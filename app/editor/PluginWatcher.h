#pragma once
// Watch for rebuilds: reloads a plugin file into the document (EditorDocument::reloadPlugin)
// when a build replaces it.
//
// A linker or a copy replaces the file, often by writing another one and renaming it over:
// the watcher then loses the file, so its folder is watched too and the file is watched again
// once it is back. A build touches the file several times; the reload waits until it has
// been quiet for settleMs, and runs only when the file's size or time stamp changed since
// the last attempt (a refused build is not tried again until it changes).

#include <QDateTime>
#include <QFileSystemWatcher>
#include <QHash>
#include <QObject>
#include <QSet>
#include <QString>
#include <QStringList>
#include <QTimer>

namespace weft::editor {

class EditorDocument;
struct PluginReloadReport;

class PluginWatcher : public QObject {
    Q_OBJECT
public:
    static constexpr int kSettleMs = 300;

    explicit PluginWatcher(EditorDocument& document, QObject* parent = nullptr);

    // Paths are taken as absolute paths; the registry's records name files that way.
    void setWatched(const QString& file, bool on);
    bool isWatched(const QString& file) const;
    QStringList watchedFiles() const;

Q_SIGNALS:
    void reloaded(const QString& file, const weft::editor::PluginReloadReport& report);

private:
    struct Stamp {
        qint64 size = -1;
        QDateTime modified;
        bool operator==(const Stamp&) const = default;
    };
    static Stamp stampOf(const QString& file);
    void onFolderChanged(const QString& folder);
    void onFileChanged(const QString& file);
    void reloadSettled();

    EditorDocument& document_;
    QFileSystemWatcher watcher_;
    QTimer settle_;
    QHash<QString, Stamp> files_;  // watched file -> stamp of the last build seen
    QSet<QString> pending_;        // changed, waiting for the build to settle
};

}  // namespace weft::editor
