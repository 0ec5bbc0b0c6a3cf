#include "MeshGroupsDialog.h"

#include "EditorDocument.h"

#include <weft/VertexGroups.h>

#include <QDialogButtonBox>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QTableWidget>
#include <QUndoStack>
#include <QVBoxLayout>

#include <set>

namespace weft::editor {

MeshGroupsDialog::MeshGroupsDialog(EditorDocument& document, QWidget* parent)
    : QDialog(parent), document_(document) {
    setWindowTitle(tr("Mesh Groups"));
    table_ = new QTableWidget(0, 2);
    table_->setHorizontalHeaderLabels({tr("Group"), tr("Vertices")});
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    colors_ = new QLabel;
    colors_->setWordWrap(true);
    pin_ = new QPushButton(tr("Pin Group"));
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close);
    buttons->addButton(pin_, QDialogButtonBox::ActionRole);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(table_);
    layout->addWidget(colors_);
    layout->addWidget(buttons);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(pin_, &QPushButton::clicked, this, [this] {
        QString error;
        if (!pinSelectedGroup(&error) && !error.isEmpty())
            QMessageBox::warning(this, tr("Pin Group"), error);
    });
    refresh();
}

void MeshGroupsDialog::refresh() {
    std::vector<VertexGroup> groups;
    std::size_t colours = 0;
    bool hasColours = false;
    if (document_.hasScene())
        document_.controller().locked([&] {
            const Cloth& cloth = document_.controller().simulation().cloth();
            groups = cloth.groups;
            hasColours = !cloth.color.empty();
            std::set<std::array<float, 3>> distinct;
            for (const Vec3& c : cloth.color) distinct.insert({c.x(), c.y(), c.z()});
            colours = distinct.size();
        });
    table_->setRowCount(int(groups.size()));
    for (std::size_t g = 0; g < groups.size(); ++g) {
        table_->setItem(int(g), 0, new QTableWidgetItem(QString::fromStdString(groups[g].name)));
        table_->setItem(int(g), 1,
                        new QTableWidgetItem(QString::number(groups[g].vertices.size())));
    }
    colors_->setText(groups.empty() ? tr("The cloth's mesh file has no groups.") : QString());
    if (hasColours)
        colors_->setText(colors_->text() + (groups.empty() ? " " : "") +
                         tr("The mesh file has vertex colours (%n distinct): pin them with "
                            "`color: [r, g, b]`.",
                            nullptr, int(colours)));
    pin_->setEnabled(!groups.empty());
}

bool MeshGroupsDialog::pinSelectedGroup(QString* error) {
    const auto rows = table_->selectionModel()->selectedRows();
    if (rows.isEmpty()) {
        if (error) *error = tr("Select a group first.");
        return false;
    }
    const std::string name = table_->item(rows.front().row(), 0)->text().toStdString();
    std::vector<Index> vertices;
    document_.controller().locked([&] {
        const Cloth& cloth = document_.controller().simulation().cloth();
        if (const VertexGroup* group = findGroup(cloth, name))
            for (Index vertex : group->vertices)
                if (!cloth.isPinned(vertex)) vertices.push_back(vertex);
    });
    QUndoStack& undo = document_.undoStack();
    undo.beginMacro(tr("Pin group %1").arg(QString::fromStdString(name)));
    bool pinned = true;
    for (Index vertex : vertices)
        if (!document_.setVertexPinned(vertex, true, error)) {
            pinned = false;
            break;
        }
    undo.endMacro();
    return pinned;
}

}  // namespace weft::editor
