// The problems a scene file can have, as the loader reports them: each at its place in the
// file, all of them at once.

#include <weft/SceneIO.h>

namespace weft {

std::string Diagnostic::toString() const {
    std::string where = file;
    if (line > 0) {
        where += (where.empty() ? "" : ":") + std::to_string(line);
        if (column > 0) where += ":" + std::to_string(column);
    }
    return where.empty() ? message : where + ": " + message;
}

namespace {

std::string joinDiagnostics(const std::vector<Diagnostic>& diagnostics) {
    std::string text;
    for (const Diagnostic& d : diagnostics) text += (text.empty() ? "" : "\n") + d.toString();
    return text;
}

}  // namespace

SceneError::SceneError(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(joinDiagnostics(diagnostics)), diagnostics_(std::move(diagnostics)) {}

}  // namespace weft
