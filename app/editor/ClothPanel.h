#pragma once
// The cloth's panel: its source (a grid and its size, or a mesh file), its mass, the three
// spring classes and its texture, with the editors of the component panels, made from the
// cloth's field specs (ClothParameters.h). An edit goes through EditorDocument::setCloth: the
// cloth is built anew (undoable); a refused description shows why and leaves the cloth as it
// was; pins that the new cloth cannot keep are listed.

#include "ParameterEditors.h"

#include <weft/ClothSpec.h>

#include <QHash>
#include <QString>
#include <QWidget>

class QGroupBox;
class QLabel;

namespace weft::editor {

class EditorDocument;

class ClothPanel : public QWidget {
    Q_OBJECT
public:
    explicit ClothPanel(EditorDocument& document, QWidget* parent = nullptr);

    // Shows the cloth's description now.
    void refresh();

    ParameterEditor* editor(const QString& field) const { return editors_.value(field); }
    // The reason the last edit was refused; empty after an edit that was applied.
    QString lastError() const;
    // What the last edit changed beside the cloth (pins dropped); empty when nothing.
    QString lastNotes() const;

private:
    void applyEdit(const ParamSpec& spec, const ParamValue& value);

    EditorDocument& document_;
    QHash<QString, ParameterEditor*> editors_;
    QHash<QString, QGroupBox*> sections_;
    QLabel* summary_ = nullptr;
    QLabel* error_ = nullptr;
    QLabel* notes_ = nullptr;
};

}  // namespace weft::editor
