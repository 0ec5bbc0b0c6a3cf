#include <weft/Scene.h>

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
std::string componentNames(const Scene& scene) {
    std::string text;
    for (Component* c : scene.components()) text += (text.empty() ? "" : ", ") + c->name();
    return text.empty() ? "none" : text;
}
}  // namespace

void Scene::setFromAssignment(const std::string& assignment) {
    const auto equals = assignment.find('=');
    const auto dot = assignment.find('.');
    if (equals == std::string::npos || dot == std::string::npos || dot > equals || dot == 0 || dot + 1 == equals)
        throw ParameterError("'" + assignment + "': expected NAME.PARAM=VALUE");
    const std::string componentName = assignment.substr(0, dot);
    const std::string parameter = assignment.substr(dot + 1, equals - dot - 1);
    Component* component = find(componentName);
    if (!component)
        throw ParameterError("'" + assignment + "': no component named '" + componentName +
                             "'; the scene has " + componentNames(*this));
    component->params().setFromString(parameter, assignment.substr(equals + 1));
}

std::vector<std::string> Scene::problems() const {
    std::vector<std::string> found;
    if (!integrator) found.push_back("the scene has no integrator");
    std::set<std::string> names;
    for (Component* c : components())
        if (!names.insert(c->name()).second)
            found.push_back("two components are named '" + c->name() +
                            "'; give one a distinct `name:`");
    for (const SceneEvent& event : events) {
        Component* target = find(event.component);
        if (!target)
            found.push_back("event at " + std::to_string(event.at) + " s names no component '" +
                            event.component + "'; the scene has " + componentNames(*this));
        else if (!target->findAction(event.action))
            found.push_back("event at " + std::to_string(event.at) + " s: " + event.component +
                            " has no action '" + event.action + "'");
    }
    return found;
}

}  // namespace weft
