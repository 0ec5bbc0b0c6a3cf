#include "CommandLineEdits.h"

#include "EditorDocument.h"

#include <weft/ClothParameters.h>

#include <exception>
#include <string>

namespace weft::editor {

bool applyAssignment(EditorDocument& document, const QString& assignment, QString* error) {
    const auto fail = [&](const QString& why) {
        if (error) *error = QString("--set %1: %2").arg(assignment, why);
        return false;
    };
    if (!document.hasScene()) return fail("no scene is open");
    const std::string text = assignment.toStdString();
    const auto equals = text.find('=');
    const auto dot = text.find('.');
    if (equals == std::string::npos || dot == std::string::npos || dot > equals || dot == 0 ||
        dot + 1 == equals)
        return fail("expected NAME.PARAM=VALUE");
    const std::string name = text.substr(0, dot);
    const std::string parameter = text.substr(dot + 1, equals - dot - 1);
    const std::string value = text.substr(equals + 1);

    Component* component =
        document.controller().locked([&] { return document.scene().find(name); });
    QString refused;
    try {
        if (!component && name == kClothName) {
            // Checked by the cloth's reflection first, then built anew as the cloth panel does.
            ClothSpec cloth = document.cloth();
            setClothFieldFromString(cloth, parameter, value);
            if (!document.setCloth(cloth, &refused)) return fail(refused);
            return true;
        }
        if (!component) {
            QStringList names;
            document.controller().locked([&] {
                for (Component* c : document.scene().components())
                    names << QString::fromStdString(c->name());
            });
            return fail(QString("no component named '%1'; the scene has %2")
                            .arg(QString::fromStdString(name), names.join(", ")));
        }
        const Parameter* declared =
            document.controller().locked([&] { return component->params().find(parameter); });
        if (!declared && parameter == "enabled") {
            ParamSpec spec;
            spec.name = "enabled";
            spec.type = ParamType::Bool;
            document.setEnabled(*component,
                                std::get<bool>(parseValue(spec, value, component->name())));
            return true;
        }
        if (!declared) {
            // The parameter set's own message, which lists the parameters there are.
            document.controller().locked([&] { component->params().get(parameter); });
            return fail("no such parameter");
        }
        ParamValue parsed;
        if (declared->spec.type == ParamType::Enum) {
            // A choice by its name (or an old spelling), which the parameter checks.
            const auto first = value.find_first_not_of(" \t");
            const auto last = value.find_last_not_of(" \t");
            parsed =
                first == std::string::npos ? std::string() : value.substr(first, last - first + 1);
        } else {
            parsed = parseValue(declared->spec, value, component->name());
        }
        if (!document.setParameter(*component, parameter, parsed, &refused)) return fail(refused);
        return true;
    } catch (const std::exception& e) {
        return fail(QString::fromStdString(e.what()));
    }
}

bool applyPin(EditorDocument& document, const QString& vertex, QString* error) {
    bool number = false;
    const int index = vertex.trimmed().toInt(&number);
    QString refused;
    if (!number) {
        refused = "not a vertex index";
    } else if (!document.hasScene()) {
        refused = "no scene is open";
    } else if (document.setVertexPinned(index, true, &refused)) {
        return true;
    }
    if (error) *error = QString("--pin %1: %2").arg(vertex, refused);
    return false;
}

}  // namespace weft::editor
