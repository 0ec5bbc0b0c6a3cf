#include <weft/StepFailureText.h>

#include <algorithm>

namespace weft {

std::string stepFailureText(const SimulationError& error, const Registry& registry) {
    std::string text = error.what();
    const std::string& type = error.componentType();
    if (type.empty()) return text;
    // The loaded file that registered the type; none for a type the program itself added.
    // The last record wins: after a live reload the file's newest build provides the type.
    const PluginFileInfo* provider = nullptr;
    for (const PluginFileInfo& file : registry.files())
        if (file.status == PluginStatus::Loaded &&
            std::find(file.types.begin(), file.types.end(), type) != file.types.end())
            provider = &file;
    if (!provider) return text;
    return text + " (type " + type + ", from plugin " + provider->file.string() + ")";
}

}  // namespace weft
