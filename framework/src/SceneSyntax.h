#pragma once
// The YAML layer of a scene file: its documents, and its syntax errors explained.

#include "SceneReader.h"

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace weft::detail {

// YAML::LoadAll, except that it always returns (or throws YAML::ParserException): see the
// definition for the text that makes yaml-cpp loop.
std::vector<YAML::Node> loadDocuments(const std::string& text);

// The parser's message, with what usually causes it: a tab in the indentation, a bracket
// never closed (reported where it opens), a line indented differently from its siblings.
void reportSyntaxError(SceneReader& reader, const std::string& text,
                       const YAML::ParserException& e);

}  // namespace weft::detail
