#pragma once
// The parameters and actions of one component, in a panel built from its reflection alone:
// a section per parameter group, one editor per parameter, one button per action.
//
// Edits go through EditorDocument::setParameter (undoable, applied between two steps).
// Values that change behind the panel — an undo, an action, the simulation — are noticed
// through document.parameterChanged and by polling the parameter set's revision counter.

#include "ParameterEditors.h"

#include <weft/Component.h>

#include <QHash>
#include <QString>
#include <QWidget>
#include <cstdint>
#include <map>
#include <set>
#include <vector>

class QLabel;
class QPushButton;
class QScrollArea;
class QTimer;

namespace weft::editor {

class EditorDocument;

class ParameterPanel : public QWidget {
    Q_OBJECT
public:
    explicit ParameterPanel(EditorDocument& document, QWidget* parent = nullptr);

    // The component shown; nullptr empties the panel.
    void setComponent(Component* component);
    Component* component() const { return component_; }

    // Reads the component's values now and shows those that changed.
    void refresh();

    ParameterEditor* editor(const QString& parameter) const;
    QList<ParameterEditor*> editors() const;
    QPushButton* actionButton(const QString& action) const;
    // The reason the last edit was refused; empty after an edit that was applied.
    QString lastError() const;

    static constexpr int kPollIntervalMs = 200;

private:
    void build();
    void clear();
    void applyEdit(const ParamSpec& spec, const ParamValue& value);
    void runAction(Action action);
    bool componentInScene() const;  // call outside locked()
    void showError(const QString& message);
    // Marks a parameter a track animates: a key mark on its label, its editor read-only.
    void showAsAnimated(QLabel& label, ParameterEditor& editor);

    EditorDocument& document_;
    Component* component_ = nullptr;
    std::string owner_;  // the component's name, for messages
    std::vector<ParamSpec> specs_;
    std::vector<Action> actions_;  // copies without run(): the panel never calls it directly
    std::map<std::string, ParamValue> shown_;
    std::set<std::string> tracked_;  // parameters a scene track animates
    std::uint64_t revision_ = 0;

    QLabel* title_ = nullptr;
    QLabel* description_ = nullptr;
    QLabel* error_ = nullptr;
    QScrollArea* scroll_ = nullptr;
    QWidget* content_ = nullptr;
    QHash<QString, ParameterEditor*> editors_;
    QHash<QString, QPushButton*> actionButtons_;
    QTimer* poll_ = nullptr;
};

}  // namespace weft::editor
