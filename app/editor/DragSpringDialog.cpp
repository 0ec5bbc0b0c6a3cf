#include "DragSpringDialog.h"

#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QSettings>
#include <QVBoxLayout>

namespace weft::editor {

namespace {
const char* kStiffnessKey = "dragSpring/stiffness";
const char* kMaxForceKey = "dragSpring/maxForce";
}  // namespace

DragSpringSettings loadDragSpringSettings() {
    const QSettings stored;
    DragSpringSettings s;
    s.stiffness = stored.value(kStiffnessKey, s.stiffness).toDouble();
    s.maxForce = stored.value(kMaxForceKey, s.maxForce).toDouble();
    return s.clamped();
}

void saveDragSpringSettings(const DragSpringSettings& settings) {
    QSettings stored;
    const DragSpringSettings s = settings.clamped();
    stored.setValue(kStiffnessKey, s.stiffness);
    stored.setValue(kMaxForceKey, s.maxForce);
}

DragSpringDialog::DragSpringDialog(const DragSpringSettings& settings, QWidget* parent)
    : QDialog(parent) {
    setObjectName(QStringLiteral("dragSpringDialog"));
    setWindowTitle(tr("Drag Spring"));
    auto* help = new QLabel(
        tr("The mouse pulls a particle by a spring towards the cursor. Its force never exceeds "
           "the maximum, so that a stiff cloth is pulled, not torn apart or crumpled."),
        this);
    help->setWordWrap(true);
    stiffness_ = new QDoubleSpinBox(this);
    stiffness_->setObjectName(QStringLiteral("stiffness"));
    stiffness_->setRange(DragSpringSettings::kMinStiffness, DragSpringSettings::kMaxStiffness);
    stiffness_->setDecimals(1);
    stiffness_->setSuffix(QStringLiteral(" N/m"));
    stiffness_->setValue(settings.stiffness);
    maxForce_ = new QDoubleSpinBox(this);
    maxForce_->setObjectName(QStringLiteral("maxForce"));
    maxForce_->setRange(DragSpringSettings::kMinForce, DragSpringSettings::kMaxForce);
    maxForce_->setDecimals(4);
    maxForce_->setSuffix(QStringLiteral(" N"));
    maxForce_->setValue(settings.maxForce);
    auto* form = new QFormLayout;
    form->addRow(tr("Stiffness"), stiffness_);
    form->addRow(tr("Maximum force"), maxForce_);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(help);
    layout->addLayout(form);
    layout->addWidget(buttons);
}

DragSpringSettings DragSpringDialog::settings() const {
    DragSpringSettings s;
    s.stiffness = stiffness_->value();
    s.maxForce = maxForce_->value();
    return s.clamped();
}

}  // namespace weft::editor
