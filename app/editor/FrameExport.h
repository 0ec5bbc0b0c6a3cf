#pragma once
// File > Export Frame as OBJ and File > Screenshot: the cloth as it is now, through libweft's
// OBJ writer (the frames of `weft run --export DIR`), and the viewport's image as a PNG.

#include <QString>

namespace weft::editor {

class EditorDocument;
class Viewport;

// Writes the running cloth, between two steps, to an OBJ file (atomically). False with
// *error naming the file and the reason.
bool exportFrameAsObj(EditorDocument& document, const QString& path, QString* error = nullptr);
// Saves what the viewport shows, at its size in device pixels, as a PNG. False with *error.
bool saveScreenshot(Viewport& viewport, const QString& path, QString* error = nullptr);

}  // namespace weft::editor
