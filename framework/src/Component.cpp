#include <weft/Component.h>

namespace weft {

const char* componentKindName(ComponentKind kind) {
    switch (kind) {
    case ComponentKind::Force: return "force";
    case ComponentKind::Integrator: return "integrator";
    case ComponentKind::Collider: return "collider";
    case ComponentKind::Constraint: return "constraint";
    }
    return "unknown";
}

const char* componentKindListKey(ComponentKind kind) {
    switch (kind) {
    case ComponentKind::Force: return "forces";
    case ComponentKind::Integrator: return "integrator";
    case ComponentKind::Collider: return "colliders";
    case ComponentKind::Constraint: return "constraints";
    }
    return "unknown";
}

Component::~Component() = default;

void Component::setType(std::string type) {
    type_ = std::move(type);
    params_.setOwner(name());
}

void Component::setName(std::string name) {
    name_ = std::move(name);
    params_.setOwner(this->name());
}

const Action* Component::findAction(const std::string& name) const {
    for (const Action& a : actions_)
        if (a.name == name) return &a;
    return nullptr;
}

void Component::invoke(const std::string& action, ActionContext& context, const ActionArgs& args) {
    const Action* a = findAction(action);
    if (!a) {
        std::string detail = "no action '" + action + "'";
        if (actions_.empty()) {
            detail += " (it has no actions)";
        } else {
            detail += "; its actions are";
            for (std::size_t k = 0; k < actions_.size(); ++k)
                detail += (k ? ", " : " ") + actions_[k].name;
        }
        throw ParameterError(name(), "", detail);
    }
    const std::string owner = name() + "." + action;
    ActionArgs checked;
    for (const ParamSpec& spec : a->args) {
        const auto given = args.find(spec.name);
        checked[spec.name] =
            given == args.end() ? spec.defaultValue : checkValue(spec, given->second, owner);
    }
    for (const auto& [argName, value] : args) {
        (void)value;
        if (!checked.count(argName))
            throw ParameterError(name(), action, "no argument '" + argName + "'");
    }
    a->run(context, checked);
}

void Component::attach(Cloth&) {}

std::filesystem::path Component::resolvePath(const std::string& file) const {
    const std::filesystem::path path(file);
    return path.is_absolute() || sceneDirectory_.empty() ? path : sceneDirectory_ / path;
}

void Component::addAction(Action action) { actions_.push_back(std::move(action)); }

}  // namespace weft
