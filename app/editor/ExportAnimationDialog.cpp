#include "ExportAnimationDialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

namespace weft::editor {

namespace {

constexpr ExportFormat kFormats[] = {ExportFormat::Glb,  ExportFormat::Gltf,
                                     ExportFormat::Usda, ExportFormat::Pc2,
                                     ExportFormat::Mdd,  ExportFormat::ObjFrames};

QString formatLabel(ExportFormat format) {
    switch (format) {
    case ExportFormat::Glb: return QObject::tr("glTF binary (.glb): web and glTF viewers");
    case ExportFormat::Gltf: return QObject::tr("glTF (.gltf): one text file");
    case ExportFormat::Usda: return QObject::tr("USD stage (.usda)");
    case ExportFormat::Pc2: return QObject::tr("PC2 point cache (.pc2): Blender, Maya, Houdini");
    case ExportFormat::Mdd: return QObject::tr("MDD point cache (.mdd)");
    case ExportFormat::ObjFrames: return QObject::tr("OBJ per frame (a folder)");
    }
    return {};
}

// The path with the extension of `format` (none for a folder).
QString withExtension(const QString& path, ExportFormat format) {
    const QFileInfo info(path);
    const QString stem = info.path() + "/" + info.completeBaseName();
    return stem + QString::fromLatin1(exportFormatExtension(format));
}

QDoubleSpinBox* spinBox(double min, double max, double value, const QString& suffix) {
    auto* box = new QDoubleSpinBox;
    box->setRange(min, max);
    box->setDecimals(3);
    box->setValue(value);
    box->setSuffix(suffix);
    return box;
}

}  // namespace

ExportAnimationDialog::ExportAnimationDialog(const QString& suggestedPath, QWidget* parent)
    : QDialog(parent) {
    setWindowTitle(tr("Export Animation"));
    format_ = new QComboBox;
    for (ExportFormat format : kFormats) format_->addItem(formatLabel(format), int(format));
    path_ = new QLineEdit(withExtension(suggestedPath, ExportFormat::Glb));
    auto* browse = new QPushButton(tr("Browse…"));
    auto* pathRow = new QHBoxLayout;
    pathRow->addWidget(path_, 1);
    pathRow->addWidget(browse);
    start_ = spinBox(0, 1e6, 0, tr(" s"));
    end_ = spinBox(0, 1e6, 2, tr(" s"));
    rate_ = spinBox(1, 1000, 30, tr(" fps"));
    colliders_ = new QCheckBox(tr("Export the colliders too (glTF and USD)"));
    problem_ = new QLabel;
    problem_->setStyleSheet("color: #c0392b");

    auto* form = new QFormLayout;
    form->addRow(tr("Format:"), format_);
    form->addRow(tr("File or folder:"), pathRow);
    form->addRow(tr("From:"), start_);
    form->addRow(tr("To:"), end_);
    form->addRow(tr("Frame rate:"), rate_);
    form->addRow(QString(), colliders_);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    buttons->button(QDialogButtonBox::Ok)->setText(tr("Export"));
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(problem_);
    layout->addWidget(buttons);

    connect(format_, &QComboBox::currentIndexChanged, this, [this] { formatChosen(); });
    connect(browse, &QPushButton::clicked, this, [this] { ExportAnimationDialog::browse(); });
    connect(path_, &QLineEdit::textChanged, this, [this] { validate(); });
    connect(start_, &QDoubleSpinBox::valueChanged, this, [this] { validate(); });
    connect(end_, &QDoubleSpinBox::valueChanged, this, [this] { validate(); });
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    validate();
}

AnimationExportSettings ExportAnimationDialog::settings() const {
    AnimationExportSettings settings;
    settings.path = path_->text().toStdString();
    settings.startTime = start_->value();
    settings.endTime = end_->value();
    settings.options.frameRate = rate_->value();
    settings.options.withColliders = colliders_->isChecked();
    return settings;
}

void ExportAnimationDialog::formatChosen() {
    const auto format = ExportFormat(format_->currentData().toInt());
    path_->setText(withExtension(path_->text(), format));
}

void ExportAnimationDialog::browse() {
    const auto format = ExportFormat(format_->currentData().toInt());
    QString chosen;
    if (format == ExportFormat::ObjFrames) {
        chosen = QFileDialog::getExistingDirectory(this, tr("Export OBJ frames to"), path_->text());
    } else {
        const QString extension = QString::fromLatin1(exportFormatExtension(format));
        chosen = QFileDialog::getSaveFileName(this, tr("Export animation to"), path_->text(),
                                              formatLabel(format) + " (*" + extension + ")");
    }
    if (!chosen.isEmpty()) path_->setText(chosen);
}

// The format the path asks for must exist and the range must hold a frame: otherwise Export
// stays off and the line below says why.
void ExportAnimationDialog::validate() {
    QString problem;
    try {
        const ExportFormat format = exportFormatFor(path_->text().toStdString());
        const int index = format_->findData(int(format));
        if (index >= 0 && index != format_->currentIndex()) {
            const QSignalBlocker quiet(format_);
            format_->setCurrentIndex(index);
        }
        colliders_->setEnabled(format == ExportFormat::Glb || format == ExportFormat::Gltf ||
                               format == ExportFormat::Usda);
    } catch (const ExportError& e) {
        problem = QString::fromUtf8(e.what());
    }
    if (problem.isEmpty() && end_->value() < start_->value())
        problem = tr("The range ends before it starts.");
    problem_->setText(problem);
    problem_->setVisible(!problem.isEmpty());
    if (auto* buttons = findChild<QDialogButtonBox*>())
        buttons->button(QDialogButtonBox::Ok)->setEnabled(problem.isEmpty());
}

}  // namespace weft::editor
