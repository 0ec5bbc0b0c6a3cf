#include "ShortcutsDialog.h"

#include <QAction>
#include <QDialogButtonBox>
#include <QHeaderView>
#include <QLabel>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QTableWidget>
#include <QVBoxLayout>

namespace weft::editor {

namespace {

void collect(const QMenu& menu, const QString& path, QList<ShortcutsDialog::Entry>& out) {
    for (QAction* action : menu.actions()) {
        const QString text = action->text().remove('&');
        if (QMenu* sub = action->menu()) {
            collect(*sub, path + QStringLiteral(" > ") + text, out);
            continue;
        }
        QStringList keys;
        for (const QKeySequence& k : action->shortcuts())
            keys << k.toString(QKeySequence::NativeText);
        if (!keys.isEmpty()) out.push_back({keys.join(QStringLiteral(", ")), text, path});
    }
}

}  // namespace

QList<ShortcutsDialog::Entry> ShortcutsDialog::entries(const QMainWindow& window) {
    QList<Entry> list;
    for (QAction* action : window.menuBar()->actions())
        if (QMenu* menu = action->menu()) collect(*menu, action->text().remove('&'), list);
    const QString viewport = tr("Viewport");
    const QList<Entry> own = {
        {tr("Left drag"), tr("Orbit (on the background); pull a particle (on the cloth)"),
         viewport},
        {tr("Middle drag, Shift+left drag"), tr("Pan"), viewport},
        {tr("Wheel"), tr("Zoom"), viewport},
        {tr("Ctrl+click"), tr("Pin or unpin a particle"), viewport},
        {tr("Arrows, Page Up, Page Down"), tr("Move the pin selected with M"), viewport},
        {tr("Esc"), tr("Deselect the pin; in a text field, leave it"), viewport},
    };
    list.append(own);
    return list;
}

ShortcutsDialog::ShortcutsDialog(QMainWindow& window) : QDialog(&window) {
    setObjectName(QStringLiteral("shortcutsDialog"));
    setWindowTitle(tr("Keyboard Shortcuts"));
    const QList<Entry> list = entries(window);
    table_ = new QTableWidget(int(list.size()), 3, this);
    table_->setHorizontalHeaderLabels({tr("Keys"), tr("Does"), tr("Where")});
    table_->verticalHeader()->hide();
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setSelectionMode(QAbstractItemView::NoSelection);
    table_->setFocusPolicy(Qt::NoFocus);
    for (int row = 0; row < list.size(); ++row) {
        table_->setItem(row, 0, new QTableWidgetItem(list[row].keys));
        table_->setItem(row, 1, new QTableWidgetItem(list[row].what));
        table_->setItem(row, 2, new QTableWidgetItem(list[row].where));
    }
    table_->resizeColumnsToContents();
    table_->horizontalHeader()->setStretchLastSection(true);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(new QLabel(tr("Every key works wherever the focus is in the window, "
                                    "except while a text field is being edited: Enter or "
                                    "Esc leaves it."),
                                 this));
    layout->addWidget(table_, 1);
    layout->addWidget(buttons);
    resize(640, 560);
}

}  // namespace weft::editor
