#pragma once
// View > Drag Spring…: the mouse spring's stiffness and maximum force (DragSpring.h), kept in
// the settings (QSettings "dragSpring/stiffness", "dragSpring/maxForce") from one session to
// the next.

#include "DragSpring.h"

#include <QDialog>

class QDoubleSpinBox;

namespace weft::editor {

DragSpringSettings loadDragSpringSettings();
void saveDragSpringSettings(const DragSpringSettings& settings);

class DragSpringDialog : public QDialog {
    Q_OBJECT
public:
    DragSpringDialog(const DragSpringSettings& settings, QWidget* parent = nullptr);
    DragSpringSettings settings() const;

private:
    QDoubleSpinBox* stiffness_ = nullptr;
    QDoubleSpinBox* maxForce_ = nullptr;
};

}  // namespace weft::editor
