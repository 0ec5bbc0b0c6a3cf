#pragma once
// Edits given on the editor's command line: `--set NAME.PARAM=VALUE` (the grammar and the
// names of `weft run --set`, `cloth.FIELD=VALUE` included) and `--pin VERTEX`. Each is made
// as the panels and the mouse make it, through EditorDocument's edit functions: one undo
// step, the scene modified, the views told. Scripts and tests use them to edit a scene
// without a mouse.

#include <QString>

namespace weft::editor {

class EditorDocument;

// False with *error saying what is wrong (no `=`, no such component or parameter, a value
// refused); then nothing changed.
bool applyAssignment(EditorDocument& document, const QString& assignment, QString* error);
// Pins the vertex as Ctrl+click does (EditorDocument::setVertexPinned). False with *error
// for a text that is no vertex index, or a vertex the cloth lacks.
bool applyPin(EditorDocument& document, const QString& vertex, QString* error);

}  // namespace weft::editor
