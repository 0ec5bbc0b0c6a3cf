#include "SceneNodes.h"

namespace weft::detail {

Where whereOf(const YAML::Mark& mark) {
    if (mark.is_null()) return {};
    return {mark.line + 1, mark.column + 1};
}

Where whereOf(const YAML::Node& node) {
    if (!node.IsDefined()) return {};
    return whereOf(node.Mark());
}

std::optional<std::pair<std::string, std::string>> splitComponentDot(const std::string& text) {
    const auto dot = text.find('.');
    if (dot == std::string::npos || dot == 0 || dot + 1 == text.size()) return std::nullopt;
    return std::pair{text.substr(0, dot), text.substr(dot + 1)};
}

std::string joinNames(const std::vector<std::string>& names) {
    std::string text;
    for (std::size_t k = 0; k < names.size(); ++k) text += (k ? ", " : "") + names[k];
    return text;
}

std::string describe(const YAML::Node& node) {
    if (!node.IsDefined() || node.IsNull()) return "nothing";
    if (node.IsMap()) return "a map";
    if (node.IsSequence()) return "a list";
    if (node.Tag() == "!") return "the string \"" + node.Scalar() + "\"";
    return "'" + node.Scalar() + "'";
}

bool isPlainScalar(const YAML::Node& node) { return node.IsScalar() && node.Tag() != "!"; }

}  // namespace weft::detail
