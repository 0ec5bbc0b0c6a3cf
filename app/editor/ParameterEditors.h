#pragma once
// One small editor widget per parameter type, made from a ParamSpec alone, so that a
// component from any plugin gets its panel without the editor knowing the component.
//
// setValue() shows a value without emitting anything (the panel calls it when the value
// changed behind it); valueEdited() is emitted only when the user commits a change: Enter
// or focus loss for text, each step for spin boxes, sliders, check boxes and combo boxes.

#include <weft/Parameter.h>

#include <QDoubleSpinBox>
#include <QMetaType>
#include <QString>
#include <QWidget>

class QCheckBox;
class QComboBox;
class QLineEdit;
class QSlider;
class QSpinBox;
class QToolButton;

Q_DECLARE_METATYPE(weft::ParamValue)

namespace weft::editor {

// "help\nUnit: N\nRange: [0, 100]": the tooltip of a parameter's label and editor.
QString parameterToolTip(const ParamSpec& spec);
// "strength (N)", or the name alone when the parameter has no unit.
QString parameterLabel(const ParamSpec& spec);

class ParameterEditor : public QWidget {
    Q_OBJECT
public:
    const ParamSpec& spec() const { return spec_; }

    // Shows the value; emits nothing.
    virtual void setValue(const ParamValue& value) = 0;
    // The value the editor shows now (what an action's dialog collects).
    virtual ParamValue value() const = 0;

Q_SIGNALS:
    void valueEdited(const weft::ParamValue& value);

protected:
    ParameterEditor(ParamSpec spec, QWidget* parent);

private:
    ParamSpec spec_;
};

// The editor for spec.type, showing spec.defaultValue until setValue() is called.
ParameterEditor* createParameterEditor(const ParamSpec& spec, QWidget* parent = nullptr);

// A double spin box that shows as many decimals as the value needs (0.001, not 0.0010000),
// while keeping enough internal decimals that small values such as a time step of 1e-6
// are not rounded to zero.
class RealSpinBox : public QDoubleSpinBox {
    Q_OBJECT
public:
    explicit RealSpinBox(QWidget* parent = nullptr);
    QString textFromValue(double value) const override;
    // Wide enough for the value shown and a few more digits, not for the widest value of
    // the range (a bound of 1e9 with 6 decimals would make every field 20 digits wide).
    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;
};

// Real: a spin box, and a slider when the range has both ends (logarithmic when the range
// is positive and spans three decades or more, as a time step's does).
class RealEditor : public ParameterEditor {
    Q_OBJECT
public:
    RealEditor(const ParamSpec& spec, QWidget* parent);
    void setValue(const ParamValue& value) override;
    ParamValue value() const override;
    QDoubleSpinBox* spinBox() const;
    QSlider* slider() const { return slider_; }  // nullptr without a closed range

private:
    int sliderPosition(double value) const;
    double sliderValue(int position) const;
    void syncSlider();

    RealSpinBox* spin_ = nullptr;
    QSlider* slider_ = nullptr;
    bool logarithmic_ = false;
};

class IntEditor : public ParameterEditor {
    Q_OBJECT
public:
    IntEditor(const ParamSpec& spec, QWidget* parent);
    void setValue(const ParamValue& value) override;
    ParamValue value() const override;
    QSpinBox* spinBox() const { return spin_; }

private:
    QSpinBox* spin_ = nullptr;
};

class BoolEditor : public ParameterEditor {
    Q_OBJECT
public:
    BoolEditor(const ParamSpec& spec, QWidget* parent);
    void setValue(const ParamValue& value) override;
    ParamValue value() const override;
    QCheckBox* checkBox() const { return check_; }

private:
    QCheckBox* check_ = nullptr;
};

class EnumEditor : public ParameterEditor {
    Q_OBJECT
public:
    EnumEditor(const ParamSpec& spec, QWidget* parent);
    void setValue(const ParamValue& value) override;
    ParamValue value() const override;
    QComboBox* comboBox() const { return combo_; }

private:
    QComboBox* combo_ = nullptr;
};

class Vec3Editor : public ParameterEditor {
    Q_OBJECT
public:
    Vec3Editor(const ParamSpec& spec, QWidget* parent);
    void setValue(const ParamValue& value) override;
    ParamValue value() const override;
    QDoubleSpinBox* spinBox(int axis) const;

private:
    RealSpinBox* spins_[3] = {nullptr, nullptr, nullptr};
};

// String: a line edit committed by Enter or focus loss; an unchanged text emits nothing.
class StringEditor : public ParameterEditor {
    Q_OBJECT
public:
    StringEditor(const ParamSpec& spec, QWidget* parent);
    void setValue(const ParamValue& value) override;
    ParamValue value() const override;
    QLineEdit* lineEdit() const { return edit_; }

private:
    void commit();

    QLineEdit* edit_ = nullptr;
    QString shown_;
};

// File: a path line edit and a "…" button opening a file dialog with spec.fileFilter. A
// file chosen under the base directory (the scene's folder) is stored relative to it, as
// the scene format resolves relative paths against the scene file.
class FileEditor : public ParameterEditor {
    Q_OBJECT
public:
    FileEditor(const ParamSpec& spec, QWidget* parent);
    void setValue(const ParamValue& value) override;
    ParamValue value() const override;
    void setBaseDirectory(const QString& directory) { baseDirectory_ = directory; }
    QLineEdit* lineEdit() const { return edit_; }
    QToolButton* browseButton() const { return browse_; }
    // What a path chosen in the dialog is stored as.
    QString storedPath(const QString& chosenPath) const;

private:
    void commit();
    void browse();

    QLineEdit* edit_ = nullptr;
    QToolButton* browse_ = nullptr;
    QString shown_;
    QString baseDirectory_;
};

// IntList: "0, 31" in a line edit. Text that does not parse, or an element out of range,
// is marked red with the reason as tooltip and is not applied.
class IntListEditor : public ParameterEditor {
    Q_OBJECT
public:
    IntListEditor(const ParamSpec& spec, QWidget* parent);
    void setValue(const ParamValue& value) override;
    ParamValue value() const override;  // the last valid value when the text is invalid
    QLineEdit* lineEdit() const { return edit_; }
    bool hasInvalidText() const { return invalid_; }

private:
    void validate();  // marks the text; true when it parses
    void commit();
    void setInvalid(bool invalid, const QString& reason);

    QLineEdit* edit_ = nullptr;
    IntList shown_;
    bool invalid_ = false;
};

}  // namespace weft::editor
