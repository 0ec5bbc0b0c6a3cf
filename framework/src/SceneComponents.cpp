// A component written in a scene: its type from the registry, its name, whether it is
// enabled, and each parameter through ParameterSet::set, so that a value is checked here
// exactly as `--set` and the editor check it. A type that cannot be made says why: a plugin
// that did not load, or a constructor that threw.

#include "SceneComponents.h"

#include <weft/Collider.h>
#include <weft/Constraint.h>
#include <weft/Force.h>

#include <algorithm>
#include <optional>

namespace weft::detail {

namespace {

const std::vector<std::string> kComponentKeys = {"type", "name", "enabled"};

}  // namespace

std::shared_ptr<Component> readComponent(SceneReader& reader, ScenePlaces& places,
                                         const Registry& registry, const YAML::Node& node,
                                         Where where, ComponentKind kind, const std::string& what) {
    const std::string kindName = componentKindName(kind);
    auto validTypes = [&] {
        std::vector<std::string> names;
        for (const ComponentInfo* info : registry.components(kind)) names.push_back(info->type);
        return names.empty() ? std::string("none are loaded") : joinNames(names);
    };
    if (!node.IsMap()) {
        reader.error(node.IsNull() ? where : whereOf(node),
                     what + ": expected a map {type: ..., parameters}, got " + describe(node));
        return nullptr;
    }
    const auto fields = reader.readMap(node, where, what);
    if (!fields) return nullptr;

    const Field* typeField = fields->find("type");
    if (!typeField) {
        reader.error(whereOf(node),
                     what + " has no `type`; valid " + kindName + " types: " + validTypes());
        return nullptr;
    }
    const auto type = reader.text(*typeField, what + ".type");
    if (!type) return nullptr;

    std::optional<std::string> name;
    if (const Field* nameField = fields->find("name")) {
        name = reader.text(*nameField, what + ".name");
        if (name && (name->empty() || name->find_first_of(". =\t") != std::string::npos)) {
            reader.error(nameField->where(),
                         what + ".name '" + *name +
                             "': a component name is a word without '.', '=' or spaces "
                             "(it is written NAME.PARAM in --set and events)");
            name.reset();
        }
    }

    std::shared_ptr<Component> component;
    try {
        component = registry.create(*type, kind);
    } catch (const UnknownTypeError& e) {
        // The type may be missing because its plugin did not load: say which files failed.
        std::string message = e.what();
        std::vector<std::string> failed;
        for (const PluginFileInfo& file : registry.files())
            if (file.status != PluginStatus::Loaded)
                failed.push_back(file.file.string() + " (" + pluginStatusName(file.status) +
                                 (file.message.empty() ? "" : ": " + file.message) + ")");
        if (!registry.find(*type) && !failed.empty())
            message += "; plugin files that did not load: " + joinNames(failed);
        reader.error(typeField->where(), message);
        places.failedNames.insert(name ? *name : *type);
        return nullptr;
    } catch (...) {
        // The plugin's own code (its constructor) threw: the type exists but cannot be made.
        std::string reason = "an exception that is not a std::exception";
        try {
            throw;
        } catch (const std::exception& e) {
            reason = e.what();
        } catch (...) {
        }
        const std::string origin = registry.originOf(*type);
        reader.error(typeField->where(), what + ": creating a '" + *type + "'" +
                                             (origin.empty() ? "" : " (from " + origin + ")") +
                                             " failed: its constructor threw: " + reason);
        places.failedNames.insert(name ? *name : *type);
        return nullptr;
    }
    if (name) component->setName(*name);
    places.components[component.get()] =
        fields->find("name") && name ? fields->find("name")->where() : typeField->where();

    if (const Field* enabledField = fields->find("enabled"))
        if (const auto on = reader.boolean(*enabledField, component->name() + ".enabled"))
            component->setEnabled(*on);

    ParameterSet& params = component->params();
    for (const Field& f : fields->list) {
        if (std::find(kComponentKeys.begin(), kComponentKeys.end(), f.key) != kComponentKeys.end())
            continue;
        const Parameter* parameter = params.find(f.key);
        if (!parameter) {
            const auto names = params.names();
            const std::string who =
                component->hasExplicitName() ? component->name() + " (" + *type + ")" : *type;
            reader.error(f.keyWhere(),
                         who + " has no parameter '" + f.key + "'; " +
                             (names.empty() ? std::string("it has no parameters")
                                            : "its parameters are " + joinNames(names)) +
                             " (besides type, name, enabled)");
            continue;
        }
        places.parameters[component.get()][f.key] = f.where();
        const auto value = reader.paramValue(parameter->spec, f, component->name());
        if (!value) continue;
        try {
            params.set(f.key, *value);
        } catch (const ParameterError& e) {
            reader.error(f.where(), e.what());
        }
    }
    return component;
}

template <class T>
void readComponentList(SceneReader& reader, ScenePlaces& places, const Registry& registry,
                       const Fields& root, ComponentKind kind,
                       std::vector<std::shared_ptr<T>>& target) {
    const std::string key = componentKindListKey(kind);
    const Field* f = root.find(key);
    if (!f || f->value.IsNull()) return;
    if (!f->value.IsSequence()) {
        reader.error(f->where(), key + ": expected a list of components (- {type: ...}), got " +
                                     describe(f->value));
        return;
    }
    for (std::size_t k = 0; k < f->value.size(); ++k) {
        const YAML::Node item = f->value[k];
        auto component = readComponent(reader, places, registry, item, whereOf(item), kind,
                                       key + "[" + std::to_string(k) + "]");
        if (!component) continue;
        auto typed = std::dynamic_pointer_cast<T>(component);
        if (!typed) {
            reader.error(whereOf(item), key + "[" + std::to_string(k) + "]: '" + component->type() +
                                            "' does not derive from the " +
                                            componentKindName(kind) + " class");
            continue;
        }
        target.push_back(std::move(typed));
    }
}

template void readComponentList(SceneReader&, ScenePlaces&, const Registry&, const Fields&,
                                ComponentKind, std::vector<std::shared_ptr<Force>>&);
template void readComponentList(SceneReader&, ScenePlaces&, const Registry&, const Fields&,
                                ComponentKind, std::vector<std::shared_ptr<Collider>>&);
template void readComponentList(SceneReader&, ScenePlaces&, const Registry&, const Fields&,
                                ComponentKind, std::vector<std::shared_ptr<Constraint>>&);

}  // namespace weft::detail
