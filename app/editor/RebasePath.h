#pragma once
// A relative path of a scene (a mesh, a texture, a component's file) written against one
// folder, rewritten against another, so that it names the same file: what Save As does to
// the scene it moves, and what an undo does to a value recorded before the scene moved.

#include <filesystem>
#include <string>

namespace weft::editor {

// `path` unchanged when it is empty or absolute, or when the folders are the same.
std::string rebasePath(const std::string& path, const std::filesystem::path& from,
                       const std::filesystem::path& to);

}  // namespace weft::editor
