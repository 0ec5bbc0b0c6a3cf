#pragma once
// The text forms of values, one grammar for every front end: the plain scalars of a YAML
// scene, `--set NAME.PARAM=VALUE` and the editor's text fields. A text that one of them
// accepts the others accept with the same meaning, and one that one refuses they refuse.
// The grammar is documented in docs/scene-format.md, section "Values".

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace weft::detail {

// A real number: YAML's decimal form (1, -2.5, 1e-3, .5, +3), .nan, .inf and -.inf, any
// case, with or without the dot. Nothing else: no hexadecimal, no "infinity", no digit
// separators. `outOfRange` is set when the text is a number that a double cannot hold.
std::optional<double> readReal(const std::string& text, bool* outOfRange = nullptr);

// An integer written as one (12, -7, +3) that 64 bits hold.
std::optional<std::int64_t> readInteger(const std::string& text);

// An integer, or a real that is one exactly (32.0, 1e3) and small enough (below 9e15) that
// the double it was read as held it exactly.
std::optional<std::int64_t> readIntegral(const std::string& text);

// true, yes, on / false, no, off, in any case. YAML 1.2 reads only true and false as
// booleans; the other words are kept because scenes of format 1 use them. Numbers are not
// booleans: 1 and 0 are refused, as a YAML 1.2 reader would read them as integers.
std::optional<bool> readBoolean(const std::string& text);

// The text without the spaces and tabs around it.
std::string trimmed(const std::string& text);

// The items of a list written on one line: "1,2,3", "1 2 3" or "[1, 2, 3]".
std::vector<std::string> listItems(const std::string& text);

}  // namespace weft::detail
