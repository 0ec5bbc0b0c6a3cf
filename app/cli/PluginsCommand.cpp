// weft plugins: every plugin file with its status, and every component type with its kind,
// description, parameters and actions, as text or JSON.

#include "Arguments.h"
#include "Commands.h"
#include "ExitCodes.h"
#include "JsonWriter.h"
#include "PluginLoading.h"

#include <iostream>
#include <variant>

namespace weft::cli {

namespace {


void writeSpecJson(JsonWriter& json, const ParamSpec& spec) {
    json.beginObject();
    json.key("name");
    json.value(spec.name);
    json.key("type");
    json.value(paramTypeName(spec.type));
    json.key("default");
    json.value(spec.defaultValue);
    json.key("min");
    spec.min ? json.value(*spec.min) : json.null();
    json.key("max");
    spec.max ? json.value(*spec.max) : json.null();
    json.key("unit");
    json.value(spec.unit);
    json.key("group");
    json.value(spec.group);
    json.key("help");
    json.value(spec.help);
    if (!spec.choices.empty()) {
        json.key("choices");
        json.beginArray();
        for (const auto& c : spec.choices) json.value(c);
        json.endArray();
    }
    json.endObject();
}

std::string specLine(const ParamSpec& spec) {
    std::string line =
        spec.name + " (" + paramTypeName(spec.type) + ") = " + formatValue(spec.defaultValue);
    if (spec.min || spec.max)
        line += "  range [" + (spec.min ? formatValue(*spec.min) : std::string("-inf")) + ", " +
                (spec.max ? formatValue(*spec.max) : std::string("inf")) + "]";
    if (!spec.unit.empty()) line += "  " + spec.unit;
    if (!spec.choices.empty()) {
        line += "  choices:";
        for (const auto& c : spec.choices) line += " " + c;
    }
    if (!spec.help.empty()) line += "  -- " + spec.help;
    return line;
}

// A component to describe, with its defaults. A constructor that throws is reported with the
// type and the plugin file it came from, so that the author knows where to look.
std::shared_ptr<Component> createForListing(const Registry& registry, const ComponentInfo& info) {
    const std::string what = "creating a '" + info.type + "' (from " +
                             registry.originOf(info.type) + ") failed: its constructor threw: ";
    try {
        return registry.create(info.type);
    } catch (const std::exception& e) {
        throw std::runtime_error(what + e.what());
    } catch (...) {
        throw std::runtime_error(what + "an exception that is not a std::exception");
    }
}

void printText(const Registry& registry) {
    std::cout << "Plugin files:\n";
    if (registry.files().empty()) std::cout << "  (none found)\n";
    for (const PluginFileInfo& file : registry.files()) {
        std::cout << "  " << file.file.string() << ": " << pluginStatusName(file.status);
        if (file.status == PluginStatus::Loaded) {
            std::cout << " (" << file.name << " " << file.version << ":";
            for (const auto& t : file.types) std::cout << " " << t;
            std::cout << ")";
        } else {
            std::cout << ": " << file.message;
        }
        std::cout << "\n";
    }
    std::cout << "\nComponent types:\n";
    for (const ComponentInfo* info : registry.components()) {
        std::cout << "\n  " << info->type << " [" << componentKindName(info->kind) << "] "
                  << info->description << "\n";
        const auto component = createForListing(registry, *info);
        for (const Parameter& p : component->params().all())
            std::cout << "    " << specLine(p.spec) << "\n";
        for (const Action& a : component->actions()) {
            std::cout << "    action " << a.name;
            if (!a.help.empty()) std::cout << "  -- " << a.help;
            std::cout << "\n";
            for (const ParamSpec& arg : a.args) std::cout << "      " << specLine(arg) << "\n";
        }
    }
}

void printJson(const Registry& registry) {
    JsonWriter json;
    json.beginObject();
    json.key("plugins");
    json.beginArray();
    for (const PluginFileInfo& file : registry.files()) {
        json.beginObject();
        json.key("file");
        json.value(file.file.string());
        json.key("status");
        json.value(pluginStatusName(file.status));
        json.key("message");
        json.value(file.message);
        json.key("name");
        json.value(file.name);
        json.key("version");
        json.value(file.version);
        json.key("description");
        json.value(file.description);
        json.key("types");
        json.beginArray();
        for (const auto& t : file.types) json.value(t);
        json.endArray();
        json.endObject();
    }
    json.endArray();
    json.key("components");
    json.beginArray();
    for (const ComponentInfo* info : registry.components()) {
        const auto component = createForListing(registry, *info);
        json.beginObject();
        json.key("type");
        json.value(info->type);
        json.key("kind");
        json.value(componentKindName(info->kind));
        json.key("description");
        json.value(info->description);
        json.key("origin");
        json.value(registry.originOf(info->type));
        json.key("parameters");
        json.beginArray();
        for (const Parameter& p : component->params().all()) writeSpecJson(json, p.spec);
        json.endArray();
        json.key("actions");
        json.beginArray();
        for (const Action& a : component->actions()) {
            json.beginObject();
            json.key("name");
            json.value(a.name);
            json.key("help");
            json.value(a.help);
            json.key("arguments");
            json.beginArray();
            for (const ParamSpec& arg : a.args) writeSpecJson(json, arg);
            json.endArray();
            json.endObject();
        }
        json.endArray();
        json.endObject();
    }
    json.endArray();
    json.endObject();
    std::cout << json.text() << "\n";
}

}  // namespace

int pluginsCommand(const std::vector<std::string>& rawArgs) {
    std::optional<Arguments> parsed;
    try {
        parsed.emplace(rawArgs, std::set<std::string>{"--plugin-dir"},
                       std::set<std::string>{"--json"});
        if (!parsed->positionals().empty()) throw UsageError("plugins takes no file");
    } catch (const UsageError& e) {
        std::cerr << "weft plugins: " << e.what() << "\n";
        return kExitBadInput;
    }
    // The status of every file is the output here, so no warnings on stderr.
    auto registry = loadRegistry(parsed->values("--plugin-dir"), true);
    try {
        parsed->has("--json") ? printJson(*registry) : printText(*registry);
    } catch (const std::exception& e) {  // a component whose constructor throws
        std::cerr << "weft plugins: " << e.what() << "\n";
        return kExitBadInput;
    }
    bool allLoaded = true;
    for (const PluginFileInfo& file : registry->files())
        allLoaded &= file.status == PluginStatus::Loaded;
    return allLoaded ? kExitSuccess : kExitBadInput;
}

}  // namespace weft::cli
