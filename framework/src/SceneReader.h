#pragma once
// What every section of the scene loader shares: the list of problems found so far, and the
// readers of maps and values that add to it. A reader that meets a problem reports it at its
// place in the file and returns nothing; the section goes on with the next part, so that one
// pass over the file finds every problem it can.

#include "SceneNodes.h"

#include <weft/Parameter.h>
#include <weft/SceneIO.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace weft::detail {

class SceneReader {
public:
    explicit SceneReader(std::string file) : file_(std::move(file)) {}

    const std::string& file() const { return file_; }

    // Reporting.
    void error(Where where, std::string message) {
        diagnostics_.push_back({file_, where.line, where.column, std::move(message)});
    }
    // How many problems were found so far: a section compares it before and after a part.
    std::size_t errorCount() const { return diagnostics_.size(); }
    // The problems in the order they were found; the reader is left empty.
    std::vector<Diagnostic> takeDiagnostics() { return std::move(diagnostics_); }

    // Structure.
    std::optional<Fields> readMap(const YAML::Node& node, Where where, const std::string& what);
    void checkKeys(const Fields& fields, const std::vector<std::string>& valid,
                   const std::string& what);

    // Values. `what` names the value in the message ("cloth.grid.rows").
    std::optional<double> number(const Field& f, const std::string& what);
    std::optional<double> finiteNumber(const Field& f, const std::string& what);
    std::optional<double> positive(const Field& f, const std::string& what);
    std::optional<double> nonNegative(const Field& f, const std::string& what);
    std::optional<std::int64_t> integer(const YAML::Node& node, Where where,
                                        const std::string& what);
    std::optional<bool> boolean(const Field& f, const std::string& what);
    std::optional<std::string> text(const Field& f, const std::string& what);
    std::optional<Vec3d> vector3(const Field& f, const std::string& what, bool finite);
    // A component's parameter (`owner` is its name) or an action's argument (NAME.ACTION).
    std::optional<ParamValue> paramValue(const ParamSpec& spec, const Field& f,
                                         const std::string& owner);

private:
    std::string file_;
    std::vector<Diagnostic> diagnostics_;
};

}  // namespace weft::detail
