#include "PluginsDialog.h"

#include "EditorDocument.h"
#include "PluginWatcher.h"

#include <QBrush>
#include <QCheckBox>
#include <QColor>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QStringList>
#include <QTableWidget>
#include <QVBoxLayout>

namespace weft::editor {

namespace {

QTableWidget* makeTable(const QStringList& headers, QWidget* parent) {
    auto* table = new QTableWidget(0, static_cast<int>(headers.size()), parent);
    table->setHorizontalHeaderLabels(headers);
    table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table->setSelectionBehavior(QAbstractItemView::SelectRows);
    table->setSelectionMode(QAbstractItemView::SingleSelection);
    table->verticalHeader()->hide();
    table->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table->horizontalHeader()->setStretchLastSection(true);
    table->setWordWrap(false);
    return table;
}

QTableWidgetItem* item(const QString& text, const QString& toolTip = {}) {
    auto* cell = new QTableWidgetItem(text);
    cell->setToolTip(toolTip.isEmpty() ? text : toolTip);
    return cell;
}

QString firstLine(const QString& text) {
    const qsizetype end = text.indexOf(QLatin1Char('\n'));
    return end < 0 ? text : text.left(end) + QStringLiteral(" …");
}

}  // namespace

PluginsDialog::PluginsDialog(Registry& registry, QWidget* parent)
    : QDialog(parent), registry_(registry) {
    setWindowTitle(tr("Plugins"));
    resize(960, 600);

    files_ = makeTable({tr("File"), tr("Status"), tr("Plugin"), tr("Version"), tr("Types"),
                        tr("Message")},
                       this);
    types_ = makeTable({tr("Type"), tr("Kind"), tr("Origin"), tr("Description")}, this);

    auto* load = new QPushButton(tr("Load plugin file…"), this);
    load->setToolTip(tr("Load one more plugin library (*.so)"));
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    buttons->addButton(load, QDialogButtonBox::ActionRole);
    connect(load, &QPushButton::clicked, this, &PluginsDialog::browse);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);

    // Shown when the dialog has a document to reload into (the second constructor).
    reload_ = new QPushButton(tr("Reload"), this);
    reload_->setToolTip(tr("Load the selected file's current build and put its components in the "
                           "running scene in place of the old ones, with their values"));
    watch_ = new QCheckBox(tr("Watch for rebuilds"), this);
    watch_->setToolTip(tr("Reload the selected file whenever a build replaces it"));
    reloadStatus_ = new QLabel(this);
    reloadStatus_->setWordWrap(true);
    reloadStatus_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    auto* reloadRow = new QHBoxLayout;
    reloadRow->addWidget(reload_);
    reloadRow->addWidget(watch_);
    reloadRow->addStretch(1);
    for (QWidget* w : {static_cast<QWidget*>(reload_), static_cast<QWidget*>(watch_),
                       static_cast<QWidget*>(reloadStatus_)})
        w->hide();

    auto* layout = new QVBoxLayout(this);
    layout->addWidget(new QLabel(tr("Plugin files"), this));
    layout->addWidget(files_, 1);
    layout->addLayout(reloadRow);
    layout->addWidget(reloadStatus_);
    layout->addWidget(new QLabel(tr("Component types"), this));
    layout->addWidget(types_, 2);
    layout->addWidget(buttons);

    refresh();
}

PluginsDialog::PluginsDialog(EditorDocument& document, PluginWatcher& watcher, QWidget* parent)
    : PluginsDialog(document.registry(), parent) {
    document_ = &document;
    watcher_ = &watcher;
    reload_->show();
    watch_->show();
    connect(reload_, &QPushButton::clicked, this, [this] {
        const QString file = selectedFile();
        if (!file.isEmpty()) reloadPluginFile(file);
    });
    connect(watch_, &QCheckBox::toggled, this, [this](bool on) {
        const QString file = selectedFile();
        if (!file.isEmpty()) watcher_->setWatched(file, on);
    });
    connect(files_, &QTableWidget::itemSelectionChanged, this,
            &PluginsDialog::updateReloadControls);
    connect(watcher_, &PluginWatcher::reloaded, this,
            [this](const QString& file, const PluginReloadReport& report) {
                refresh();
                showReload(file, report);
            });
    updateReloadControls();
}

QString PluginsDialog::selectedFile() const {
    const QList<QTableWidgetItem*> selected = files_->selectedItems();
    if (selected.isEmpty()) return {};
    const int row = selected.front()->row();
    const std::vector<PluginFileInfo>& files = registry_.files();
    if (row < 0 || static_cast<std::size_t>(row) >= files.size()) return {};
    return QString::fromStdString(files[static_cast<std::size_t>(row)].file.string());
}

void PluginsDialog::updateReloadControls() {
    const QString file = selectedFile();
    reload_->setEnabled(document_ && !file.isEmpty());
    watch_->setEnabled(watcher_ && !file.isEmpty());
    const QSignalBlocker quiet(watch_);
    watch_->setChecked(watcher_ && !file.isEmpty() && watcher_->isWatched(file));
}

PluginReloadReport PluginsDialog::reloadPluginFile(const QString& path) {
    if (!document_) return {};
    const PluginReloadReport report = document_->reloadPlugin(path);
    refresh();
    showReload(path, report);
    Q_EMIT pluginReloaded(path, report);
    Q_EMIT pluginsChanged();
    return report;
}

void PluginsDialog::showReload(const QString& file, const PluginReloadReport& report) {
    selectFile(QFileInfo(file).absoluteFilePath().toStdString());
    QStringList lines{report.message};
    lines << report.notes;
    reloadStatus_->setText(lines.join('\n'));
    reloadStatus_->setStyleSheet(report.loaded ? QString() : QStringLiteral("color: #b00020;"));
    reloadStatus_->show();
}

void PluginsDialog::refresh() {
    const std::vector<PluginFileInfo>& files = registry_.files();
    files_->setRowCount(static_cast<int>(files.size()));
    for (int row = 0; row < static_cast<int>(files.size()); ++row) {
        const PluginFileInfo& info = files[static_cast<std::size_t>(row)];
        const QString path = QString::fromStdString(info.file.string());
        QStringList types;
        for (const std::string& type : info.types) types << QString::fromStdString(type);
        const QString message = QString::fromStdString(info.message);

        auto* status = item(QString::fromLatin1(pluginStatusName(info.status)));
        if (info.status != PluginStatus::Loaded) {
            status->setForeground(QBrush(QColor(0xb0, 0x00, 0x20)));
            status->setToolTip(message);
        }
        files_->setItem(row, FileColumn, item(QFileInfo(path).fileName(), path));
        files_->setItem(row, StatusColumn, status);
        files_->setItem(row, PluginColumn,
                        item(QString::fromStdString(info.name),
                             QString::fromStdString(info.description)));
        files_->setItem(row, VersionColumn, item(QString::fromStdString(info.version)));
        files_->setItem(row, TypesColumn, item(types.join(QStringLiteral(", "))));
        files_->setItem(row, MessageColumn, item(firstLine(message), message));
    }

    const std::vector<const ComponentInfo*> components = registry_.components();
    types_->setRowCount(static_cast<int>(components.size()));
    for (int row = 0; row < static_cast<int>(components.size()); ++row) {
        const ComponentInfo& info = *components[static_cast<std::size_t>(row)];
        const QString origin = QString::fromStdString(registry_.originOf(info.type));
        const QFileInfo originFile(origin);
        types_->setItem(row, TypeColumn, item(QString::fromStdString(info.type)));
        types_->setItem(row, KindColumn, item(QString::fromLatin1(componentKindName(info.kind))));
        types_->setItem(row, OriginColumn,
                        item(originFile.isAbsolute() ? originFile.fileName() : origin, origin));
        types_->setItem(row, DescriptionColumn, item(QString::fromStdString(info.description)));
    }
}

PluginStatus PluginsDialog::loadPluginFile(const QString& path) {
    // A file loaded before returns its first record: the table shows that one.
    const PluginFileInfo& info = registry_.loadFile(path.toStdString());
    const PluginStatus status = info.status;
    const std::filesystem::path file = info.file;
    refresh();
    selectFile(file);
    Q_EMIT pluginsChanged();
    return status;
}

void PluginsDialog::selectFile(const std::filesystem::path& file) {
    std::error_code error;
    const std::filesystem::path canonical = std::filesystem::weakly_canonical(file, error);
    const std::vector<PluginFileInfo>& files = registry_.files();
    for (std::size_t row = 0; row < files.size(); ++row) {
        if (files[row].file != file && (error || files[row].file != canonical)) continue;
        files_->selectRow(static_cast<int>(row));
        files_->scrollToItem(files_->item(static_cast<int>(row), FileColumn));
        break;
    }
}

void PluginsDialog::browse() {
    QString start;
    if (!registry_.files().empty())
        start = QString::fromStdString(registry_.files().back().file.parent_path().string());
    const QString path = QFileDialog::getOpenFileName(this, tr("Load plugin file"), start,
                                                      tr("Plugins (*.so);;All files (*)"));
    if (!path.isEmpty()) loadPluginFile(path);
}

}  // namespace weft::editor
