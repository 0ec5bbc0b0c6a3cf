#pragma once
// Every plugin file the registry has seen, with its status and the loader's message, and
// every component type available; loads another plugin file on request.

#include <weft/Registry.h>

#include <QDialog>
#include <QString>

class QTableWidget;

namespace weft::editor {

class PluginsDialog : public QDialog {
    Q_OBJECT
public:
    enum FilesColumn { FileColumn, StatusColumn, PluginColumn, VersionColumn, TypesColumn,
                       MessageColumn, FilesColumnCount };
    enum TypesTableColumn { TypeColumn, KindColumn, OriginColumn, DescriptionColumn,
                            TypesTableColumnCount };

    explicit PluginsDialog(Registry& registry, QWidget* parent = nullptr);

    QTableWidget* filesTable() const { return files_; }
    QTableWidget* typesTable() const { return types_; }

    // Loads one file through the registry, refreshes both tables and selects the file's row,
    // which shows the status and message of a load that failed.
    PluginStatus loadPluginFile(const QString& path);
    void refresh();

Q_SIGNALS:
    void pluginsChanged();  // a file was loaded: the list of types may have grown

private:
    void browse();

    Registry& registry_;
    QTableWidget* files_ = nullptr;
    QTableWidget* types_ = nullptr;
};

}  // namespace weft::editor
