// The `events:` section: {at: SECONDS, do: COMPONENT.ACTION, args: {...}}. The arguments are
// checked against the action's own specs when the component and the action exist; that they
// exist is the scene's judgement (Scene::problems), reported with the other scene problems.

#include "SceneEvents.h"

#include <algorithm>

namespace weft::detail {

namespace {

const std::vector<std::string> kEventKeys = {"at", "do", "args"};

}  // namespace

void readEvents(SceneReader& reader, const Field& f, Scene& scene, std::vector<Where>& places) {
    if (f.value.IsNull()) return;
    if (!f.value.IsSequence()) {
        reader.error(f.where(),
                     "events: expected a list of {at: SECONDS, do: COMPONENT.ACTION}, got " +
                         describe(f.value));
        return;
    }
    for (std::size_t k = 0; k < f.value.size(); ++k) {
        const YAML::Node item = f.value[k];
        const std::string what = "events[" + std::to_string(k) + "]";
        const auto fields = reader.readMap(item, whereOf(item), what);
        if (!fields) continue;
        reader.checkKeys(*fields, kEventKeys, what);
        SceneEvent event;
        bool ok = true;

        if (const Field* at = fields->find("at")) {
            const auto seconds = reader.nonNegative(*at, what + ".at");
            if (seconds)
                event.at = *seconds;
            else
                ok = false;
        } else {
            reader.error(whereOf(item), what + " has no `at` (the time in simulated seconds)");
            ok = false;
        }

        const Field* doField = fields->find("do");
        if (doField) {
            const auto target = reader.text(*doField, what + ".do");
            const auto parts = target ? splitComponentDot(*target) : std::nullopt;
            if (target && !parts) {
                reader.error(doField->where(),
                             what + ".do: expected COMPONENT.ACTION (like pins.release), got " +
                                 describe(doField->value));
                ok = false;
            } else if (parts) {
                event.component = parts->first;
                event.action = parts->second;
            } else {
                ok = false;
            }
        } else {
            reader.error(whereOf(item),
                         what + " has no `do` (COMPONENT.ACTION, like pins.release)");
            ok = false;
        }

        if (const Field* argsField = fields->find("args")) {
            const auto args =
                argsField->value.IsNull()
                    ? std::optional<Fields>(Fields{})
                    : reader.readMap(argsField->value, argsField->where(), what + ".args");
            // Without the component or the action there is nothing to check the arguments
            // against; that problem is reported on its own.
            const Component* target = ok ? scene.find(event.component) : nullptr;
            const Action* action = target ? target->findAction(event.action) : nullptr;
            if (args && action) {
                const std::string owner = event.component + "." + event.action;
                for (const Field& a : args->list) {
                    const auto spec =
                        std::find_if(action->args.begin(), action->args.end(),
                                     [&](const ParamSpec& s) { return s.name == a.key; });
                    if (spec == action->args.end()) {
                        std::vector<std::string> names;
                        for (const ParamSpec& s : action->args) names.push_back(s.name);
                        reader.error(a.keyWhere(),
                                     owner + " has no argument '" + a.key + "'; " +
                                         (names.empty() ? std::string("it takes none")
                                                        : "its arguments are " + joinNames(names)));
                        continue;
                    }
                    const auto value = reader.paramValue(*spec, a, owner);
                    if (!value) continue;
                    try {
                        event.args[a.key] = checkValue(*spec, *value, owner);
                    } catch (const ParameterError& e) {
                        reader.error(a.where(), e.what());
                    }
                }
            }
        }
        if (!ok) continue;
        scene.events.push_back(std::move(event));
        places.push_back(doField->where());
    }
}

}  // namespace weft::detail
