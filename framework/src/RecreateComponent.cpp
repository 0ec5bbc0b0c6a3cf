#include <weft/RecreateComponent.h>

#include <weft/Registry.h>

namespace weft {

RecreatedComponent recreateComponent(const Registry& registry, const Component& old) {
    RecreatedComponent made;
    made.component = registry.create(old.type(), old.kind());
    Component& fresh = *made.component;
    // Named first, so that a value the new build refuses is reported under the scene's name.
    if (old.hasExplicitName()) fresh.setName(old.name());
    fresh.setEnabled(old.enabled());

    const std::string owner = old.name() + ".";
    for (const Parameter& before : old.params().all()) {
        const std::string& name = before.spec.name;
        const ParamValue value = before.get();
        const Parameter* now = fresh.params().find(name);
        if (!now) {
            made.notes.push_back(owner + name + ": no longer a parameter of " + old.type() +
                                 "; the value " + formatValue(value) + " is dropped");
            continue;
        }
        if (now->spec.type != before.spec.type) {
            made.notes.push_back(owner + name + ": was " + paramTypeName(before.spec.type) +
                                 ", is now " + paramTypeName(now->spec.type) +
                                 "; it takes the default " + formatValue(now->spec.defaultValue) +
                                 " instead of " + formatValue(value));
            continue;
        }
        try {
            fresh.params().set(name, value);
        } catch (const ParameterError& e) {
            made.notes.push_back(std::string(e.what()) + "; it takes the default " +
                                 formatValue(now->spec.defaultValue));
        }
    }
    for (const Parameter& added : fresh.params().all())
        if (!old.params().contains(added.spec.name))
            made.notes.push_back(owner + added.spec.name + ": new parameter, default " +
                                 formatValue(added.spec.defaultValue));
    return made;
}

}  // namespace weft
