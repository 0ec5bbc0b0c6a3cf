#pragma once
// Simulation > Mesh Groups…: the groups of the cloth's mesh file (OBJ `g` groups and `o`
// objects, glTF nodes) with their vertex counts, and whether the file has vertex colours, so
// that a scene's `pins: {group: NAME}` can be written without opening the file elsewhere.
// Pin Group pins the selected group's vertices through the scene's pins (one undo step).

#include <QDialog>

class QLabel;
class QPushButton;
class QTableWidget;

namespace weft::editor {

class EditorDocument;

class MeshGroupsDialog : public QDialog {
    Q_OBJECT
public:
    explicit MeshGroupsDialog(EditorDocument& document, QWidget* parent = nullptr);

    QTableWidget* table() const { return table_; }
    QLabel* colorsLabel() const { return colors_; }
    QPushButton* pinButton() const { return pin_; }

    // Reads the groups of the current cloth again.
    void refresh();
    // Pins every vertex of the selected group; false (with the reason) when none is selected
    // or a pin is refused.
    bool pinSelectedGroup(QString* error = nullptr);

private:
    EditorDocument& document_;
    QTableWidget* table_ = nullptr;
    QLabel* colors_ = nullptr;
    QPushButton* pin_ = nullptr;
};

}  // namespace weft::editor
