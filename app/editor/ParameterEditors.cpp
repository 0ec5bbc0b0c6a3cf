#include "ParameterEditors.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QSignalBlocker>
#include <QSlider>
#include <QSpinBox>
#include <QStringList>
#include <QToolButton>

#include <algorithm>
#include <climits>
#include <cmath>

namespace weft::editor {

namespace {

// Spin boxes need finite bounds; a parameter without one gets a bound far beyond any
// physical value of the scenes, widened when a value beyond it is shown.
constexpr double kOpenBound = 1e9;
constexpr int kSliderSteps = 1000;

QString number(double value) { return QString::number(value, 'g', 12); }

QString rangeText(const ParamSpec& spec) {
    if (spec.min && spec.max)
        return QStringLiteral("[%1, %2]").arg(number(*spec.min), number(*spec.max));
    if (spec.min) return QStringLiteral("at least %1").arg(number(*spec.min));
    if (spec.max) return QStringLiteral("at most %1").arg(number(*spec.max));
    return {};
}

QString intListText(const IntList& list) {
    QStringList items;
    for (std::int64_t n : list) items << QString::number(n);
    return items.join(QStringLiteral(", "));
}

// Decimals that keep the smallest magnitude the parameter deals with (its bounds and its
// default) with four significant digits, so that a range such as [1e-7, 0.1] is editable.
int decimalsFor(const ParamSpec& spec) {
    double smallest = 1.0;
    auto consider = [&](double v) {
        if (v != 0 && std::isfinite(v)) smallest = std::min(smallest, std::abs(v));
    };
    if (spec.min) consider(*spec.min);
    if (spec.max) consider(*spec.max);
    if (const auto* d = std::get_if<double>(&spec.defaultValue)) consider(*d);
    const int digits = static_cast<int>(std::ceil(-std::log10(smallest))) + 4;
    return std::clamp(digits, 6, 12);
}

void setToolTips(QWidget* widget, const QString& tip) {
    widget->setToolTip(tip);
    for (QWidget* child : widget->findChildren<QWidget*>()) child->setToolTip(tip);
}

double asReal(const ParamValue& value) {
    if (const auto* d = std::get_if<double>(&value)) return *d;
    if (const auto* i = std::get_if<std::int64_t>(&value)) return static_cast<double>(*i);
    return 0;
}

QString asText(const ParamValue& value) {
    if (const auto* s = std::get_if<std::string>(&value)) return QString::fromStdString(*s);
    return QString::fromStdString(formatValue(value));
}

QHBoxLayout* tightRow(QWidget* owner) {
    auto* row = new QHBoxLayout(owner);
    row->setContentsMargins(0, 0, 0, 0);
    return row;
}

}  // namespace

QString parameterToolTip(const ParamSpec& spec) {
    QStringList lines;
    if (!spec.help.empty()) lines << QString::fromStdString(spec.help);
    if (!spec.unit.empty())
        lines << QStringLiteral("Unit: %1").arg(QString::fromStdString(spec.unit));
    const QString range = rangeText(spec);
    if (!range.isEmpty()) {
        lines << (spec.type == ParamType::IntList ? QStringLiteral("Each element: %1").arg(range)
                                                  : QStringLiteral("Range: %1").arg(range));
    }
    if (spec.type == ParamType::File && !spec.fileFilter.empty())
        lines << QStringLiteral("Files: %1").arg(QString::fromStdString(spec.fileFilter));
    lines << QStringLiteral("Default: %1")
                 .arg(QString::fromStdString(formatValue(spec.defaultValue)));
    return lines.join(QLatin1Char('\n'));
}

QString parameterLabel(const ParamSpec& spec) {
    const QString name = QString::fromStdString(spec.name);
    if (spec.unit.empty()) return name;
    return QStringLiteral("%1 (%2)").arg(name, QString::fromStdString(spec.unit));
}

ParameterEditor::ParameterEditor(ParamSpec spec, QWidget* parent)
    : QWidget(parent), spec_(std::move(spec)) {
    setObjectName(QString::fromStdString(spec_.name));
}

ParameterEditor* createParameterEditor(const ParamSpec& spec, QWidget* parent) {
    ParameterEditor* editor = nullptr;
    switch (spec.type) {
    case ParamType::Bool: editor = new BoolEditor(spec, parent); break;
    case ParamType::Int: editor = new IntEditor(spec, parent); break;
    case ParamType::Real: editor = new RealEditor(spec, parent); break;
    case ParamType::Vec3: editor = new Vec3Editor(spec, parent); break;
    case ParamType::Enum: editor = new EnumEditor(spec, parent); break;
    case ParamType::String: editor = new StringEditor(spec, parent); break;
    case ParamType::File: editor = new FileEditor(spec, parent); break;
    case ParamType::IntList: editor = new IntListEditor(spec, parent); break;
    }
    editor->setValue(spec.defaultValue);
    setToolTips(editor, parameterToolTip(spec));
    return editor;
}

// --- RealSpinBox -------------------------------------------------------------------------

RealSpinBox::RealSpinBox(QWidget* parent) : QDoubleSpinBox(parent) {
    setKeyboardTracking(false);  // one edit per Enter, not one per digit typed
    setStepType(QAbstractSpinBox::AdaptiveDecimalStepType);
    setAccelerated(true);
}

QString RealSpinBox::textFromValue(double value) const {
    QString text = locale().toString(value, 'f', decimals());
    if (!isGroupSeparatorShown()) text.remove(locale().groupSeparator());
    const QString point = locale().decimalPoint();
    if (text.contains(point)) {
        while (text.endsWith(QLatin1Char('0'))) text.chop(1);
        if (text.endsWith(point)) text.chop(point.size());
    }
    if (text == QStringLiteral("-0")) text = QStringLiteral("0");
    return text;
}

QSize RealSpinBox::sizeHint() const {
    const QSize full = QDoubleSpinBox::sizeHint();
    const QFontMetrics metrics = fontMetrics();
    // The frame and the arrows: what the base hint adds to its widest text.
    const QString widest = prefix() + textFromValue(maximum()) + suffix();
    const int chrome = std::max(0, full.width() - metrics.horizontalAdvance(widest));
    const QString shown = prefix() + textFromValue(value()) + suffix();
    const int text = std::max(metrics.horizontalAdvance(shown),
                              metrics.horizontalAdvance(prefix() + QStringLiteral("-0.0000")));
    return {std::min(full.width(), chrome + text + metrics.horizontalAdvance(QLatin1Char('0'))),
            full.height()};
}

QSize RealSpinBox::minimumSizeHint() const {
    const QSize full = QDoubleSpinBox::minimumSizeHint();
    return {std::min(full.width(), sizeHint().width()), full.height()};
}

// --- RealEditor --------------------------------------------------------------------------

RealEditor::RealEditor(const ParamSpec& spec, QWidget* parent) : ParameterEditor(spec, parent) {
    auto* row = tightRow(this);
    spin_ = new RealSpinBox(this);
    spin_->setDecimals(decimalsFor(spec));
    const double lo = spec.min.value_or(-kOpenBound);
    const double hi = spec.max.value_or(kOpenBound);
    spin_->setRange(lo, hi);
    // The step used at zero, where the adaptive step has no magnitude to follow.
    const double span = (spec.min && spec.max) ? hi - lo : 100.0;
    spin_->setSingleStep(std::pow(10.0, std::floor(std::log10(std::max(span, 1e-12) / 100.0))));

    if (spec.min && spec.max && *spec.max > *spec.min) {
        logarithmic_ = *spec.min > 0 && *spec.max / *spec.min >= 1000.0;
        slider_ = new QSlider(Qt::Horizontal, this);
        slider_->setRange(0, kSliderSteps);
        row->addWidget(slider_, 2);
        connect(slider_, &QSlider::valueChanged, this, [this](int position) {
            // The spin box emits the edit; the slider only drives it.
            spin_->setValue(sliderValue(position));
        });
    }
    row->insertWidget(0, spin_, 1);
    connect(spin_, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        syncSlider();
        Q_EMIT valueEdited(v);
    });
}

QDoubleSpinBox* RealEditor::spinBox() const { return spin_; }

int RealEditor::sliderPosition(double value) const {
    const double lo = *spec().min, hi = *spec().max;
    double t = logarithmic_ ? std::log(value / lo) / std::log(hi / lo) : (value - lo) / (hi - lo);
    if (!std::isfinite(t)) t = 0;
    return static_cast<int>(std::lround(std::clamp(t, 0.0, 1.0) * kSliderSteps));
}

double RealEditor::sliderValue(int position) const {
    const double lo = *spec().min, hi = *spec().max;
    const double t = static_cast<double>(position) / kSliderSteps;
    return logarithmic_ ? lo * std::pow(hi / lo, t) : lo + t * (hi - lo);
}

void RealEditor::syncSlider() {
    if (!slider_) return;
    const QSignalBlocker block(slider_);
    slider_->setValue(sliderPosition(spin_->value()));
}

void RealEditor::setValue(const ParamValue& value) {
    const double v = asReal(value);
    if (std::isfinite(v) && (v < spin_->minimum() || v > spin_->maximum()) &&
        !(spec().min && v < *spec().min) && !(spec().max && v > *spec().max)) {
        // A value beyond the open bound: widen it rather than show a clamped number.
        spin_->setRange(std::min(spin_->minimum(), v * 10), std::max(spin_->maximum(), v * 10));
    }
    {
        const QSignalBlocker block(spin_);
        spin_->setValue(v);
    }
    syncSlider();
}

ParamValue RealEditor::value() const { return spin_->value(); }

// --- IntEditor ---------------------------------------------------------------------------

IntEditor::IntEditor(const ParamSpec& spec, QWidget* parent) : ParameterEditor(spec, parent) {
    auto* row = tightRow(this);
    spin_ = new QSpinBox(this);
    spin_->setKeyboardTracking(false);
    const double lo = spec.min ? std::ceil(*spec.min) : static_cast<double>(INT_MIN);
    const double hi = spec.max ? std::floor(*spec.max) : static_cast<double>(INT_MAX);
    spin_->setRange(static_cast<int>(std::max(lo, static_cast<double>(INT_MIN))),
                    static_cast<int>(std::min(hi, static_cast<double>(INT_MAX))));
    row->addWidget(spin_);
    connect(spin_, &QSpinBox::valueChanged, this,
            [this](int v) { Q_EMIT valueEdited(static_cast<std::int64_t>(v)); });
}

void IntEditor::setValue(const ParamValue& value) {
    const QSignalBlocker block(spin_);
    spin_->setValue(static_cast<int>(std::clamp<double>(asReal(value), INT_MIN, INT_MAX)));
}

ParamValue IntEditor::value() const { return static_cast<std::int64_t>(spin_->value()); }

// --- BoolEditor --------------------------------------------------------------------------

BoolEditor::BoolEditor(const ParamSpec& spec, QWidget* parent) : ParameterEditor(spec, parent) {
    auto* row = tightRow(this);
    check_ = new QCheckBox(this);
    row->addWidget(check_);
    connect(check_, &QCheckBox::toggled, this, [this](bool on) { Q_EMIT valueEdited(on); });
}

void BoolEditor::setValue(const ParamValue& value) {
    const QSignalBlocker block(check_);
    const auto* b = std::get_if<bool>(&value);
    check_->setChecked(b && *b);
}

ParamValue BoolEditor::value() const { return check_->isChecked(); }

// --- EnumEditor --------------------------------------------------------------------------

EnumEditor::EnumEditor(const ParamSpec& spec, QWidget* parent) : ParameterEditor(spec, parent) {
    auto* row = tightRow(this);
    combo_ = new QComboBox(this);
    for (const std::string& choice : spec.choices) combo_->addItem(QString::fromStdString(choice));
    row->addWidget(combo_);
    connect(combo_, &QComboBox::currentIndexChanged, this, [this](int index) {
        if (index < 0 || index >= static_cast<int>(this->spec().choices.size())) return;
        Q_EMIT valueEdited(this->spec().choices[static_cast<std::size_t>(index)]);
    });
}

void EnumEditor::setValue(const ParamValue& value) {
    const QSignalBlocker block(combo_);
    combo_->setCurrentIndex(combo_->findText(asText(value)));
}

ParamValue EnumEditor::value() const { return combo_->currentText().toStdString(); }

// --- Vec3Editor --------------------------------------------------------------------------

Vec3Editor::Vec3Editor(const ParamSpec& spec, QWidget* parent) : ParameterEditor(spec, parent) {
    auto* row = tightRow(this);
    const char* axes[3] = {"x", "y", "z"};
    for (int axis = 0; axis < 3; ++axis) {
        auto* spin = new RealSpinBox(this);
        spin->setObjectName(QString::fromLatin1(axes[axis]));
        spin->setDecimals(6);
        spin->setRange(-kOpenBound, kOpenBound);
        spin->setSingleStep(0.1);
        spin->setPrefix(QStringLiteral("%1 ").arg(QLatin1String(axes[axis])));
        // Narrow enough that the three fit a panel's default width; the text scrolls within.
        spin->setMinimumWidth(spin->fontMetrics().horizontalAdvance(QStringLiteral("x -0.0")) + 18);
        row->addWidget(spin, 1);
        connect(spin, &QDoubleSpinBox::valueChanged, this,
                [this](double) { Q_EMIT valueEdited(value()); });
        spins_[axis] = spin;
    }
}

QDoubleSpinBox* Vec3Editor::spinBox(int axis) const { return spins_[std::clamp(axis, 0, 2)]; }

void Vec3Editor::setValue(const ParamValue& value) {
    const auto* v = std::get_if<Vec3d>(&value);
    const Vec3d shown = v ? *v : Vec3d::Zero();
    for (int axis = 0; axis < 3; ++axis) {
        const QSignalBlocker block(spins_[axis]);
        const double c = shown[axis];
        if (std::abs(c) > spins_[axis]->maximum())
            spins_[axis]->setRange(-std::abs(c) * 10, std::abs(c) * 10);
        spins_[axis]->setValue(c);
    }
}

ParamValue Vec3Editor::value() const {
    return Vec3d(spins_[0]->value(), spins_[1]->value(), spins_[2]->value());
}

// --- StringEditor ------------------------------------------------------------------------

StringEditor::StringEditor(const ParamSpec& spec, QWidget* parent) : ParameterEditor(spec, parent) {
    auto* row = tightRow(this);
    edit_ = new QLineEdit(this);
    row->addWidget(edit_);
    connect(edit_, &QLineEdit::editingFinished, this, &StringEditor::commit);
}

void StringEditor::commit() {
    if (edit_->text() == shown_) return;
    shown_ = edit_->text();
    Q_EMIT valueEdited(shown_.toStdString());
}

void StringEditor::setValue(const ParamValue& value) {
    shown_ = asText(value);
    const QSignalBlocker block(edit_);
    edit_->setText(shown_);
}

ParamValue StringEditor::value() const { return edit_->text().toStdString(); }

// --- FileEditor --------------------------------------------------------------------------

FileEditor::FileEditor(const ParamSpec& spec, QWidget* parent) : ParameterEditor(spec, parent) {
    auto* row = tightRow(this);
    edit_ = new QLineEdit(this);
    browse_ = new QToolButton(this);
    browse_->setText(QStringLiteral("…"));
    row->addWidget(edit_, 1);
    row->addWidget(browse_);
    connect(edit_, &QLineEdit::editingFinished, this, &FileEditor::commit);
    connect(browse_, &QToolButton::clicked, this, &FileEditor::browse);
}

QString FileEditor::storedPath(const QString& chosenPath) const {
    if (!baseDirectory_.isEmpty()) {
        const QString relative = QDir(baseDirectory_).relativeFilePath(chosenPath);
        if (!relative.startsWith(QStringLiteral(".."))) return relative;
    }
    return QDir::cleanPath(chosenPath);
}

void FileEditor::browse() {
    QString start = baseDirectory_;
    if (!edit_->text().isEmpty()) {
        const QFileInfo current(QDir(baseDirectory_), edit_->text());
        start = current.absolutePath();
    }
    QString filter = QString::fromStdString(spec().fileFilter);
    filter += (filter.isEmpty() ? QString() : QStringLiteral(";;")) + tr("All files (*)");
    const QString chosen =
        QFileDialog::getOpenFileName(this, tr("Choose %1").arg(QString::fromStdString(spec().name)),
                                     start, filter);
    if (chosen.isEmpty()) return;
    {
        const QSignalBlocker block(edit_);
        edit_->setText(storedPath(chosen));
    }
    commit();
}

void FileEditor::commit() {
    if (edit_->text() == shown_) return;
    shown_ = edit_->text();
    Q_EMIT valueEdited(shown_.toStdString());
}

void FileEditor::setValue(const ParamValue& value) {
    shown_ = asText(value);
    const QSignalBlocker block(edit_);
    edit_->setText(shown_);
}

ParamValue FileEditor::value() const { return edit_->text().toStdString(); }

// --- IntListEditor -----------------------------------------------------------------------

IntListEditor::IntListEditor(const ParamSpec& spec, QWidget* parent)
    : ParameterEditor(spec, parent) {
    auto* row = tightRow(this);
    edit_ = new QLineEdit(this);
    edit_->setPlaceholderText(QStringLiteral("0, 31"));
    row->addWidget(edit_);
    connect(edit_, &QLineEdit::textEdited, this, &IntListEditor::validate);
    connect(edit_, &QLineEdit::editingFinished, this, &IntListEditor::commit);
}

void IntListEditor::setInvalid(bool invalid, const QString& reason) {
    invalid_ = invalid;
    edit_->setStyleSheet(invalid ? QStringLiteral("QLineEdit { background-color: #f6c8c8; }")
                                 : QString());
    edit_->setToolTip(invalid ? reason : parameterToolTip(spec()));
}

void IntListEditor::validate() {
    try {
        parseValue(spec(), edit_->text().toStdString(), {});
        setInvalid(false, {});
    } catch (const ParameterError& e) {
        setInvalid(true, QString::fromStdString(e.what()));
    }
}

void IntListEditor::commit() {
    IntList list;
    try {
        list = std::get<IntList>(parseValue(spec(), edit_->text().toStdString(), {}));
    } catch (const ParameterError& e) {
        setInvalid(true, QString::fromStdString(e.what()));
        return;
    }
    setInvalid(false, {});
    if (list == shown_) return;
    shown_ = list;
    Q_EMIT valueEdited(list);
}

void IntListEditor::setValue(const ParamValue& value) {
    const auto* list = std::get_if<IntList>(&value);
    shown_ = list ? *list : IntList{};
    {
        const QSignalBlocker block(edit_);
        edit_->setText(intListText(shown_));
    }
    setInvalid(false, {});
}

ParamValue IntListEditor::value() const { return shown_; }

}  // namespace weft::editor
