#pragma once
// Every plugin file the registry has seen, with its status and the loader's message, and
// every component type available; loads another plugin file on request. Given the document,
// it also reloads the selected file after a rebuild (Reload) and watches it for rebuilds.

#include <weft/Registry.h>

#include <QDialog>
#include <QString>

class QCheckBox;
class QLabel;
class QPushButton;
class QTableWidget;

namespace weft::editor {

class EditorDocument;
class PluginWatcher;
struct PluginReloadReport;

class PluginsDialog : public QDialog {
    Q_OBJECT
public:
    enum FilesColumn {
        FileColumn,
        StatusColumn,
        PluginColumn,
        VersionColumn,
        TypesColumn,
        MessageColumn,
        FilesColumnCount
    };
    enum TypesTableColumn {
        TypeColumn,
        KindColumn,
        OriginColumn,
        DescriptionColumn,
        TypesTableColumnCount
    };

    explicit PluginsDialog(Registry& registry, QWidget* parent = nullptr);
    // With Reload and "Watch for rebuilds" for the selected file.
    PluginsDialog(EditorDocument& document, PluginWatcher& watcher, QWidget* parent = nullptr);

    QTableWidget* filesTable() const { return files_; }
    QTableWidget* typesTable() const { return types_; }

    // Loads one file through the registry, refreshes both tables and selects the file's row,
    // which shows the status and message of a load that failed.
    PluginStatus loadPluginFile(const QString& path);
    // Reloads one file through the document, refreshes, selects its row and shows the
    // outcome below the tables (in red, with the reason, when the build is refused).
    PluginReloadReport reloadPluginFile(const QString& path);
    void refresh();

    QString selectedFile() const;  // the selected row's file, or empty
    QPushButton* reloadButton() const { return reload_; }
    QCheckBox* watchCheckBox() const { return watch_; }
    QLabel* reloadStatusLabel() const { return reloadStatus_; }

Q_SIGNALS:
    void pluginsChanged();  // a file was loaded: the list of types may have grown
    void pluginReloaded(const QString& file, const weft::editor::PluginReloadReport& report);

private:
    void browse();
    void selectFile(const std::filesystem::path& file);
    void showReload(const QString& file, const PluginReloadReport& report);
    void updateReloadControls();

    Registry& registry_;
    EditorDocument* document_ = nullptr;
    PluginWatcher* watcher_ = nullptr;
    QTableWidget* files_ = nullptr;
    QTableWidget* types_ = nullptr;
    QPushButton* reload_ = nullptr;
    QCheckBox* watch_ = nullptr;
    QLabel* reloadStatus_ = nullptr;
};

}  // namespace weft::editor
