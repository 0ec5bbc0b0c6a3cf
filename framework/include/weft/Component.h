#pragma once
// The base of the four component kinds (Force, Integrator, Collider, Constraint).
//
// A component declares its parameters and actions in its constructor. It is created by the
// registry from a plugin, named by the scene (its `name:` key, or its type), and driven by
// the Simulation. Components are neither copied nor moved: parameters bind to members.

#include <weft/ParameterSet.h>

#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace weft {

struct Cloth;

enum class ComponentKind { Force, Integrator, Collider, Constraint };

const char* componentKindName(ComponentKind kind);     // "force", ...
const char* componentKindListKey(ComponentKind kind);  // "forces", ..., "integrator"

// Arguments given to an action, by name; missing ones take the declared default.
using ActionArgs = std::map<std::string, ParamValue>;

// What an action may touch when it runs: between steps, never inside one.
struct ActionContext {
    Cloth& cloth;
    double time;  // simulated seconds
};

// A named operation on a component (`pins.release`, `pins.move`), shown as a button in the
// editor and callable from scene events.
struct Action {
    std::string name;
    std::string help;
    std::vector<ParamSpec> args;
    std::function<void(ActionContext&, const ActionArgs&)> run;
};

class Component {
public:
    Component() = default;
    Component(const Component&) = delete;
    Component& operator=(const Component&) = delete;
    virtual ~Component();

    virtual ComponentKind kind() const = 0;

    // The registered type name (snake_case); set by the registry.
    const std::string& type() const { return type_; }
    void setType(std::string type);
    // The scene's name for it; the type unless the scene gave one.
    const std::string& name() const { return name_.empty() ? type_ : name_; }
    void setName(std::string name);
    bool hasExplicitName() const { return !name_.empty(); }

    bool enabled() const { return enabled_; }
    void setEnabled(bool on) { enabled_ = on; }

    ParameterSet& params() { return params_; }
    const ParameterSet& params() const { return params_; }

    const std::vector<Action>& actions() const { return actions_; }
    const Action* findAction(const std::string& name) const;
    // Runs an action after checking its arguments; throws ParameterError.
    void invoke(const std::string& action, ActionContext& context, const ActionArgs& args = {});

    // Called when the component joins a scene, and again whenever the cloth is rebuilt
    // (reset, new topology): size caches, resolve vertex selectors, check indices. Throws
    // ParameterError for a parameter that does not fit this cloth (a vertex out of range).
    virtual void attach(Cloth& cloth);

    // The folder that the component's relative file parameters (a mesh collider's `file`)
    // resolve against: the scene file's, set by the Simulation before every attach().
    const std::filesystem::path& sceneDirectory() const { return sceneDirectory_; }
    void setSceneDirectory(std::filesystem::path folder) { sceneDirectory_ = std::move(folder); }
    // A file parameter's value as a path to open: relative to sceneDirectory().
    std::filesystem::path resolvePath(const std::string& file) const;

protected:
    void addAction(Action action);

private:
    std::string type_;
    std::string name_;
    bool enabled_ = true;
    std::filesystem::path sceneDirectory_;
    ParameterSet params_;
    std::vector<Action> actions_;
};

}  // namespace weft
