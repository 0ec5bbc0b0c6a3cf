#include "ParameterPanel.h"

#include "EditorDocument.h"

#include <QDialog>
#include <QDialogButtonBox>
#include <QFont>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QScrollArea>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>

namespace weft::editor {

namespace {

// The arguments of an action, asked with the same editors as parameters. Accepting checks
// every value against its spec, so that run() never sees a value it did not declare.
class ActionDialog : public QDialog {
public:
    ActionDialog(const Action& action, const std::string& owner, QWidget* parent)
        : QDialog(parent), owner_(owner + "." + action.name) {
        setObjectName(QStringLiteral("actionDialog"));
        setWindowTitle(tr("%1: %2").arg(QString::fromStdString(owner),
                                        QString::fromStdString(action.name)));
        auto* layout = new QVBoxLayout(this);
        if (!action.help.empty()) {
            auto* help = new QLabel(QString::fromStdString(action.help), this);
            help->setWordWrap(true);
            layout->addWidget(help);
        }
        auto* form = new QFormLayout;
        for (const ParamSpec& spec : action.args) {
            ParameterEditor* editor = createParameterEditor(spec, this);
            auto* label = new QLabel(parameterLabel(spec), this);
            label->setToolTip(parameterToolTip(spec));
            label->setBuddy(editor);
            form->addRow(label, editor);
            editors_.push_back(editor);
        }
        layout->addLayout(form);
        error_ = new QLabel(this);
        error_->setStyleSheet(QStringLiteral("color: #b00020;"));
        error_->setWordWrap(true);
        error_->hide();
        layout->addWidget(error_);
        auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
        buttons->button(QDialogButtonBox::Ok)->setText(QString::fromStdString(action.name));
        connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
        connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
        layout->addWidget(buttons);
    }

    const std::vector<ParameterEditor*>& editors() const { return editors_; }
    const ActionArgs& arguments() const { return arguments_; }

    void accept() override {
        ActionArgs arguments;
        for (ParameterEditor* editor : editors_) {
            const ParamSpec& spec = editor->spec();
            const auto* list = qobject_cast<IntListEditor*>(editor);
            try {
                if (list && list->hasInvalidText())
                    throw ParameterError(owner_ + "." + spec.name + ": " +
                                         list->lineEdit()->toolTip().toStdString());
                arguments[spec.name] = checkValue(spec, editor->value(), owner_);
            } catch (const ParameterError& e) {
                error_->setText(QString::fromStdString(e.what()));
                error_->show();
                return;
            }
        }
        arguments_ = std::move(arguments);
        QDialog::accept();
    }

private:
    std::string owner_;
    std::vector<ParameterEditor*> editors_;
    QLabel* error_ = nullptr;
    ActionArgs arguments_;
};

}  // namespace

ParameterPanel::ParameterPanel(EditorDocument& document, QWidget* parent)
    : QWidget(parent), document_(document) {
    auto* layout = new QVBoxLayout(this);
    title_ = new QLabel(this);
    title_->setTextFormat(Qt::RichText);
    description_ = new QLabel(this);
    description_->setWordWrap(true);
    // The palette's own text colour, in italics: readable on any theme.
    QFont italic = description_->font();
    italic.setItalic(true);
    description_->setFont(italic);
    scroll_ = new QScrollArea(this);
    scroll_->setWidgetResizable(true);
    scroll_->setFrameShape(QFrame::NoFrame);
    error_ = new QLabel(this);
    error_->setWordWrap(true);
    error_->setStyleSheet(QStringLiteral("color: #b00020;"));
    error_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    error_->hide();
    layout->addWidget(title_);
    layout->addWidget(description_);
    layout->addWidget(scroll_, 1);
    layout->addWidget(error_);

    poll_ = new QTimer(this);
    poll_->setInterval(kPollIntervalMs);
    connect(poll_, &QTimer::timeout, this, [this] {
        if (!component_) return;
        std::uint64_t revision = 0;
        if (!componentInScene()) {
            setComponent(nullptr);
            return;
        }
        document_.controller().locked([&] { revision = component_->params().revision(); });
        if (revision != revision_) refresh();
    });

    connect(&document_, &EditorDocument::parameterChanged, this,
            [this](Component* component, const QString&) {
                if (component_ && component == component_) refresh();
            });
    connect(&document_, &EditorDocument::sceneReplaced, this, [this] { setComponent(nullptr); });
    connect(&document_, &EditorDocument::componentsChanged, this, [this] {
        if (component_ && !componentInScene()) setComponent(nullptr);
    });

    build();
}

bool ParameterPanel::componentInScene() const {
    if (!component_ || !document_.hasScene()) return false;
    return document_.controller().locked([&] {
        const std::vector<Component*> all = document_.scene().components();
        return std::find(all.begin(), all.end(), component_) != all.end();
    });
}

void ParameterPanel::setComponent(Component* component) {
    component_ = component;
    if (component_ && !componentInScene()) component_ = nullptr;
    build();
}

void ParameterPanel::clear() {
    editors_.clear();
    actionButtons_.clear();
    specs_.clear();
    actions_.clear();
    shown_.clear();
    owner_.clear();
    revision_ = 0;
    error_->clear();
    error_->hide();
    // Deleted later: a rebuild may be triggered from inside a signal of one of these widgets.
    if (QWidget* old = scroll_->takeWidget()) old->deleteLater();
    content_ = nullptr;
}

void ParameterPanel::build() {
    clear();
    if (!component_) {
        poll_->stop();
        title_->setText(tr("<i>No component selected</i>"));
        description_->clear();
        description_->hide();
        return;
    }

    std::string type;
    QString baseDirectory;
    document_.controller().locked([&] {
        const Component& c = *component_;
        owner_ = c.name();
        type = c.type();
        specs_.clear();
        for (const Parameter& p : c.params().all()) {
            specs_.push_back(p.spec);
            shown_[p.spec.name] = p.get();
        }
        for (const Action& a : c.actions()) {
            Action copy;
            copy.name = a.name;
            copy.help = a.help;
            copy.args = a.args;
            actions_.push_back(std::move(copy));
        }
        revision_ = c.params().revision();
        tracked_.clear();
        for (const ParamSpec& spec : specs_)
            if (document_.scene().isTracked(owner_, spec.name)) tracked_.insert(spec.name);
        baseDirectory = QString::fromStdString(document_.scene().baseDirectory().string());
    });

    title_->setText(QStringLiteral("<b>%1</b> &nbsp;(%2)")
                        .arg(QString::fromStdString(owner_).toHtmlEscaped(),
                             QString::fromStdString(type).toHtmlEscaped()));
    const ComponentInfo* info = document_.registry().find(type);
    description_->setText(info ? QString::fromStdString(info->description) : QString());
    description_->setVisible(info && !info->description.empty());

    content_ = new QWidget;
    auto* layout = new QVBoxLayout(content_);
    layout->setContentsMargins(0, 0, 0, 0);

    // Ungrouped parameters first, then one section per group in order of first declaration.
    std::vector<std::string> groups;
    for (const ParamSpec& spec : specs_)
        if (std::find(groups.begin(), groups.end(), spec.group) == groups.end())
            groups.push_back(spec.group);
    std::stable_partition(groups.begin(), groups.end(),
                          [](const std::string& g) { return g.empty(); });

    for (const std::string& group : groups) {
        QWidget* section = nullptr;
        if (group.empty()) {
            section = new QWidget(content_);
        } else {
            section = new QGroupBox(QString::fromStdString(group), content_);
        }
        auto* form = new QFormLayout(section);
        if (group.empty()) form->setContentsMargins(0, 0, 0, 0);
        // A label too wide for its row goes above its editor rather than pushing the editor
        // out of the panel.
        form->setRowWrapPolicy(QFormLayout::WrapLongRows);
        form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
        for (const ParamSpec& spec : specs_) {
            if (spec.group != group) continue;
            ParameterEditor* editor = createParameterEditor(spec, section);
            editor->setValue(shown_[spec.name]);
            if (auto* file = qobject_cast<FileEditor*>(editor))
                file->setBaseDirectory(baseDirectory);
            auto* label = new QLabel(parameterLabel(spec), section);
            label->setToolTip(parameterToolTip(spec));
            label->setBuddy(editor);
            if (tracked_.count(spec.name)) showAsAnimated(*label, *editor);
            if (spec.type == ParamType::Vec3) {
                // A vector's three fields on a row of their own, the full width of the panel.
                form->addRow(label);
                form->addRow(editor);
            } else {
                form->addRow(label, editor);
            }
            editors_.insert(QString::fromStdString(spec.name), editor);
            const ParamSpec specCopy = spec;
            connect(editor, &ParameterEditor::valueEdited, this,
                    [this, specCopy](const ParamValue& value) { applyEdit(specCopy, value); });
        }
        layout->addWidget(section);
    }

    if (!actions_.empty()) {
        auto* box = new QGroupBox(tr("Actions"), content_);
        auto* buttons = new QVBoxLayout(box);
        for (std::size_t k = 0; k < actions_.size(); ++k) {
            const Action& action = actions_[k];
            QString text = QString::fromStdString(action.name);
            if (!action.args.empty()) text += QStringLiteral("…");
            auto* button = new QPushButton(text, box);
            button->setObjectName(QString::fromStdString(action.name));
            button->setToolTip(QString::fromStdString(action.help));
            buttons->addWidget(button);
            actionButtons_.insert(QString::fromStdString(action.name), button);
            connect(button, &QPushButton::clicked, this, [this, k] { runAction(actions_[k]); });
        }
        layout->addWidget(box);
    }
    if (specs_.empty() && actions_.empty())
        layout->addWidget(new QLabel(tr("This component has no parameters."), content_));
    layout->addStretch(1);
    scroll_->setWidget(content_);
    poll_->start();
}

void ParameterPanel::showAsAnimated(QLabel& label, ParameterEditor& editor) {
    // As animation tools mark a keyframed property: the value is the track's at the current
    // time, shown as it changes, and not edited here (the next step would overwrite it).
    label.setText(QStringLiteral("\u25C6 ") + label.text());
    label.setToolTip(label.toolTip() + tr("<p><b>Animated</b> by a track of the scene: its value "
                                          "follows the track's keys over time.</p>"));
    editor.setEnabled(false);
    editor.setProperty("animated", true);
}

void ParameterPanel::refresh() {
    if (!component_) return;
    if (!componentInScene()) {
        setComponent(nullptr);
        return;
    }
    std::map<std::string, ParamValue> values;
    document_.controller().locked([&] {
        revision_ = component_->params().revision();
        for (const Parameter& p : component_->params().all()) values[p.spec.name] = p.get();
    });
    for (const auto& [name, value] : values) {
        ParamValue& shown = shown_[name];
        if (shown == value) continue;  // leaves an editor being typed in alone
        shown = value;
        if (ParameterEditor* editor = editors_.value(QString::fromStdString(name)))
            editor->setValue(value);
    }
}

void ParameterPanel::showError(const QString& message) {
    error_->setText(message);
    error_->setVisible(!message.isEmpty());
}

void ParameterPanel::applyEdit(const ParamSpec& spec, const ParamValue& value) {
    if (!component_) return;
    ParameterEditor* editor = editors_.value(QString::fromStdString(spec.name));
    ParamValue checked;
    try {
        checked = checkValue(spec, value, owner_);
    } catch (const ParameterError& e) {
        showError(QString::fromStdString(e.what()));
        if (editor) editor->setValue(shown_[spec.name]);
        return;
    }
    showError({});
    ParamValue& shown = shown_[spec.name];
    if (shown == checked) return;
    // The editor already shows the value: the refresh that setParameter triggers must not
    // set it again while a slider is being dragged.
    const ParamValue before = shown;
    shown = checked;
    QString error;
    if (!document_.setParameter(*component_, spec.name, checked, &error)) {
        shown_[spec.name] = before;
        showError(error);
        if (editor) editor->setValue(before);
    }
    refresh();
}

void ParameterPanel::runAction(Action action) {
    // A copy: the panel may be rebuilt while the dialog is open.
    Component* const target = component_;
    if (!target) return;
    ActionArgs arguments;
    if (!action.args.empty()) {
        ActionDialog dialog(action, owner_, this);
        if (dialog.exec() != QDialog::Accepted) return;
        arguments = dialog.arguments();
    }
    if (component_ != target) return;  // the selection changed while the dialog was open
    QString error;
    if (!document_.invokeAction(*component_, action.name, arguments, &error)) {
        QMessageBox::warning(this,
                             tr("%1: %2").arg(QString::fromStdString(owner_),
                                              QString::fromStdString(action.name)),
                             error);
    }
    refresh();
}

ParameterEditor* ParameterPanel::editor(const QString& parameter) const {
    return editors_.value(parameter);
}

QList<ParameterEditor*> ParameterPanel::editors() const { return editors_.values(); }

QPushButton* ParameterPanel::actionButton(const QString& action) const {
    return actionButtons_.value(action);
}

QString ParameterPanel::lastError() const { return error_->text(); }

}  // namespace weft::editor
