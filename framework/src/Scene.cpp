#include <weft/Scene.h>

#include <weft/ClothParameters.h>

#include <set>

namespace weft {

std::filesystem::path Scene::baseDirectory() const {
    if (file.empty()) return std::filesystem::current_path();
    return file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
}

std::vector<Component*> Scene::components() const {
    std::vector<Component*> all;
    if (integrator) all.push_back(integrator.get());
    for (const auto& c : forces) all.push_back(c.get());
    for (const auto& c : colliders) all.push_back(c.get());
    for (const auto& c : constraints) all.push_back(c.get());
    return all;
}

Component* Scene::find(const std::string& componentName) const {
    if (componentName == "integrator" && integrator) return integrator.get();
    for (Component* c : components())
        if (c->name() == componentName) return c;
    return nullptr;
}

namespace {

template <class T>
int indexIn(const std::vector<std::shared_ptr<T>>& list, const Component& component) {
    for (std::size_t k = 0; k < list.size(); ++k)
        if (list[k].get() == &component) return static_cast<int>(k);
    return -1;
}

template <class T>
void insertInto(std::vector<std::shared_ptr<T>>& list, std::shared_ptr<Component> component,
                int index) {
    auto typed = std::dynamic_pointer_cast<T>(std::move(component));
    const int size = static_cast<int>(list.size());
    const int at = index < 0 || index > size ? size : index;
    list.insert(list.begin() + at, std::move(typed));
}

template <class T>
int removeFrom(std::vector<std::shared_ptr<T>>& list, const Component& component) {
    const int at = indexIn(list, component);
    if (at >= 0) list.erase(list.begin() + at);
    return at;
}

}  // namespace

std::shared_ptr<Component> Scene::insert(std::shared_ptr<Component> component, int index) {
    switch (component->kind()) {
    case ComponentKind::Integrator: {
        std::shared_ptr<Component> previous = integrator;
        integrator = std::dynamic_pointer_cast<Integrator>(std::move(component));
        return previous;
    }
    case ComponentKind::Force: insertInto(forces, std::move(component), index); break;
    case ComponentKind::Collider: insertInto(colliders, std::move(component), index); break;
    case ComponentKind::Constraint: insertInto(constraints, std::move(component), index); break;
    }
    return nullptr;
}

int Scene::remove(const Component& component) {
    switch (component.kind()) {
    case ComponentKind::Integrator:
        if (integrator.get() != &component) return -1;
        integrator.reset();
        return 0;
    case ComponentKind::Force: return removeFrom(forces, component);
    case ComponentKind::Collider: return removeFrom(colliders, component);
    case ComponentKind::Constraint: return removeFrom(constraints, component);
    }
    return -1;
}

int Scene::indexOf(const Component& component) const {
    switch (component.kind()) {
    case ComponentKind::Integrator: return integrator.get() == &component ? 0 : -1;
    case ComponentKind::Force: return indexIn(forces, component);
    case ComponentKind::Collider: return indexIn(colliders, component);
    case ComponentKind::Constraint: return indexIn(constraints, component);
    }
    return -1;
}

std::shared_ptr<Component> Scene::share(const Component& component) const {
    if (integrator.get() == &component) return integrator;
    for (const auto& c : forces)
        if (c.get() == &component) return c;
    for (const auto& c : colliders)
        if (c.get() == &component) return c;
    for (const auto& c : constraints)
        if (c.get() == &component) return c;
    return nullptr;
}

namespace {
std::string componentNames(const Scene& scene) {
    std::string text;
    for (Component* c : scene.components()) text += (text.empty() ? "" : ", ") + c->name();
    return text.empty() ? "none" : text;
}
}  // namespace

void Scene::setFromAssignment(const std::string& assignment) {
    const auto equals = assignment.find('=');
    const auto dot = assignment.find('.');
    if (equals == std::string::npos || dot == std::string::npos || dot > equals || dot == 0 ||
        dot + 1 == equals)
        throw ParameterError("'" + assignment + "': expected NAME.PARAM=VALUE");
    const std::string componentName = assignment.substr(0, dot);
    const std::string parameter = assignment.substr(dot + 1, equals - dot - 1);
    Component* component = find(componentName);
    const std::string value = assignment.substr(equals + 1);
    if (!component && componentName == kClothName) {
        setClothFieldFromString(cloth, parameter, value);
        return;
    }
    if (!component)
        throw ParameterError("'" + assignment + "': no component named '" + componentName +
                             "'; the scene has " + componentNames(*this));
    if (parameter == "enabled" && !component->params().contains("enabled")) {
        ParamSpec spec;
        spec.name = "enabled";
        spec.type = ParamType::Bool;
        component->setEnabled(std::get<bool>(parseValue(spec, value, component->name())));
        return;
    }
    component->params().setFromString(parameter, value);
}

std::vector<SceneProblem> Scene::problems() const {
    std::vector<SceneProblem> found;
    if (!integrator)
        found.push_back(
            {SceneProblem::Kind::NoIntegrator, "the scene has no integrator", nullptr, {}, {}});
    std::set<std::string> names;
    for (Component* c : components())
        if (!names.insert(c->name()).second)
            found.push_back({SceneProblem::Kind::DuplicateName,
                             "two components are named '" + c->name() +
                                 "'; give one a distinct `name:`",
                             c,
                             {},
                             {}});
    for (std::size_t e = 0; e < events.size(); ++e) {
        const SceneEvent& event = events[e];
        Component* target = find(event.component);
        if (!target)
            found.push_back({SceneProblem::Kind::UnknownTarget,
                             "event at " + std::to_string(event.at) + " s names no component '" +
                                 event.component + "'; the scene has " + componentNames(*this),
                             nullptr, e, std::nullopt});
        else if (!target->findAction(event.action)) {
            std::string actions;
            for (const Action& a : target->actions())
                actions += (actions.empty() ? "" : ", ") + a.name;
            found.push_back({SceneProblem::Kind::UnknownAction,
                             "event at " + std::to_string(event.at) + " s: " + event.component +
                                 " has no action '" + event.action + "'; " +
                                 (actions.empty() ? std::string("it has no actions")
                                                  : "its actions are " + actions),
                             target, e, std::nullopt});
        }
    }
    for (std::size_t t = 0; t < tracks.size(); ++t) {
        const SceneTrack& track = tracks[t];
        const std::string what = "the track of " + track.component + "." + track.parameter;
        Component* target = find(track.component);
        const Parameter* parameter = target ? target->params().find(track.parameter) : nullptr;
        std::string message;
        if (!target)
            message = what + " names no component '" + track.component + "'; the scene has " +
                      componentNames(*this);
        else if (!parameter)
            message = what + ": " + track.component + " has no parameter '" + track.parameter + "'";
        else if (parameter->spec.type != ParamType::Real && parameter->spec.type != ParamType::Vec3)
            message = what + ": only a real or vec3 parameter can be keyframed; " +
                      track.parameter + " is " + paramTypeName(parameter->spec.type);
        if (!message.empty())
            found.push_back({SceneProblem::Kind::BadTrack, message, target, std::nullopt, t});
    }
    return found;
}

}  // namespace weft
