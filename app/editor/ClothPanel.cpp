#include "ClothPanel.h"

#include "EditorDocument.h"

#include <weft/ClothParameters.h>

#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QScrollArea>
#include <QVBoxLayout>

#include <algorithm>

namespace weft::editor {

namespace {

QLabel* messageLabel(const char* color, QWidget* parent) {
    auto* label = new QLabel(parent);
    label->setWordWrap(true);
    label->setStyleSheet(QStringLiteral("color: %1;").arg(QLatin1String(color)));
    label->setTextInteractionFlags(Qt::TextSelectableByMouse);
    label->hide();
    return label;
}

// Within its section a field needs no prefix: "rows (m)" under Grid, not "grid.rows".
QString sectionLabel(const ParamSpec& spec) {
    ParamSpec shown = spec;
    shown.name = spec.name.substr(spec.name.rfind('.') + 1);
    std::replace(shown.name.begin(), shown.name.end(), '_', ' ');
    return parameterLabel(shown);
}

}  // namespace

ClothPanel::ClothPanel(EditorDocument& document, QWidget* parent)
    : QWidget(parent), document_(document) {
    auto* layout = new QVBoxLayout(this);
    auto* title = new QLabel(tr("<b>Cloth</b>"), this);
    auto* description = new QLabel(
        tr("Its vertices, mass and springs. A change builds the cloth anew and starts the "
           "simulation again at 0 s; Undo brings the previous cloth back."),
        this);
    description->setWordWrap(true);
    summary_ = new QLabel(this);
    summary_->setWordWrap(true);
    layout->addWidget(title);
    layout->addWidget(description);
    layout->addWidget(summary_);

    auto* scroll = new QScrollArea(this);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    // The editors narrow to the dock's width rather than hide behind a scroll bar.
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    auto* content = new QWidget;
    auto* sections = new QVBoxLayout(content);
    sections->setContentsMargins(0, 0, 0, 0);
    for (const ParamSpec& spec : clothFieldSpecs()) {
        const QString group = QString::fromStdString(spec.group);
        QGroupBox* section = sections_.value(group);
        if (!section) {
            section = new QGroupBox(group, content);
            section->setObjectName(group);
            auto* form = new QFormLayout(section);
            form->setRowWrapPolicy(QFormLayout::WrapLongRows);
            sections->addWidget(section);
            sections_.insert(group, section);
        }
        ParameterEditor* editor = createParameterEditor(spec, section);
        auto* label = new QLabel(sectionLabel(spec), section);
        label->setToolTip(parameterToolTip(spec));
        label->setBuddy(editor);
        static_cast<QFormLayout*>(section->layout())->addRow(label, editor);
        editors_.insert(QString::fromStdString(spec.name), editor);
        const ParamSpec specCopy = spec;
        connect(editor, &ParameterEditor::valueEdited, this,
                [this, specCopy](const ParamValue& value) { applyEdit(specCopy, value); });
    }
    sections->addStretch(1);
    scroll->setWidget(content);
    layout->addWidget(scroll, 1);
    error_ = messageLabel("#b00020", this);
    notes_ = messageLabel("#8a5300", this);
    layout->addWidget(error_);
    layout->addWidget(notes_);

    connect(&document_, &EditorDocument::sceneReplaced, this, [this] {
        error_->hide();
        notes_->hide();
        refresh();
    });
    connect(&document_, &EditorDocument::clothChanged, this, &ClothPanel::refresh);
    connect(&document_, &EditorDocument::clothRefused, this, [this](const QString& message) {
        error_->setText(message);
        error_->show();
        refresh();
    });
    refresh();
}

void ClothPanel::refresh() {
    if (!document_.hasScene()) return;
    const ClothSpec cloth = document_.cloth();
    QString baseDirectory;
    std::size_t particles = 0, springs = 0;
    document_.controller().locked([&] {
        baseDirectory = QString::fromStdString(document_.scene().baseDirectory().string());
        const Cloth& built = document_.controller().simulation().cloth();
        particles = built.particleCount();
        springs = built.springs.size();
    });
    for (const ParamSpec& spec : clothFieldSpecs()) {
        ParameterEditor* editor = editors_.value(QString::fromStdString(spec.name));
        editor->setValue(clothFieldValue(cloth, spec.name));
        if (auto* file = qobject_cast<FileEditor*>(editor)) file->setBaseDirectory(baseDirectory);
    }
    // A mesh has no grid to size.
    sections_.value(QStringLiteral("Grid"))->setVisible(cloth.grid.has_value());

    QString summary = tr("%1 particles, %2 springs.").arg(particles).arg(springs);
    if (!cloth.springList.empty())
        summary += tr(" %1 of them are listed one by one in the scene file.")
                       .arg(cloth.springList.size());
    if (!cloth.mass.perVertex.empty())
        summary += tr(" The scene file gives each of %1 vertices its mass; setting the mass "
                      "gives every vertex the same.")
                       .arg(cloth.mass.perVertex.size());
    summary_->setText(summary);
}

void ClothPanel::applyEdit(const ParamSpec& spec, const ParamValue& value) {
    QString error;
    QStringList notes;
    ClothSpec cloth = document_.cloth();
    try {
        setClothField(cloth, spec.name, value);
    } catch (const ParameterError& e) {
        error = QString::fromStdString(e.what());
    }
    if (error.isEmpty()) document_.setCloth(cloth, &error, &notes);
    error_->setText(error);
    error_->setVisible(!error.isEmpty());
    notes_->setText(notes.join('\n'));
    notes_->setVisible(!notes.isEmpty());
    refresh();  // a refused value goes back to the one kept
}

QString ClothPanel::lastError() const { return error_->isHidden() ? QString() : error_->text(); }

QString ClothPanel::lastNotes() const { return notes_->isHidden() ? QString() : notes_->text(); }

}  // namespace weft::editor
