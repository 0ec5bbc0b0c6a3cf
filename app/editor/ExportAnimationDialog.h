#pragma once
// File > Export Animation…: where to (the format follows the file's extension, or a folder
// for OBJ frames), which stretch of simulated time, at which frame rate, and whether the
// colliders go along.

#include "AnimationExportJob.h"

#include <QDialog>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;

namespace weft::editor {

class ExportAnimationDialog : public QDialog {
    Q_OBJECT
public:
    // `suggestedPath`: the scene's file name without its extension, in its folder.
    explicit ExportAnimationDialog(const QString& suggestedPath, QWidget* parent = nullptr);

    AnimationExportSettings settings() const;

    QComboBox* formatBox() const { return format_; }
    QLineEdit* pathEdit() const { return path_; }
    QDoubleSpinBox* startBox() const { return start_; }
    QDoubleSpinBox* endBox() const { return end_; }
    QDoubleSpinBox* rateBox() const { return rate_; }
    QCheckBox* collidersBox() const { return colliders_; }

private:
    void formatChosen();
    void browse();
    void validate();

    QComboBox* format_ = nullptr;
    QLineEdit* path_ = nullptr;
    QDoubleSpinBox* start_ = nullptr;
    QDoubleSpinBox* end_ = nullptr;
    QDoubleSpinBox* rate_ = nullptr;
    QCheckBox* colliders_ = nullptr;
    QLabel* problem_ = nullptr;
};

}  // namespace weft::editor
