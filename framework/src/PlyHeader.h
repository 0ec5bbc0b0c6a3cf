#pragma once
// A PLY file's header: its format and the elements it declares, each with its count and its
// properties, in file order. Read by PlyReader before any byte of data, so that every count
// the data is read by is known and checked first.
//
// `comment` and `obj_info` lines, and lines no keyword starts (an old Blender's `Created by
// Blender3D 247 - www.blender.org, ...`), are skipped wherever they stand; the `property`
// lines after them still belong to the last `element`.

#include "MeshFileWords.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace weft {

enum class PlyFormat { Ascii, BinaryLittleEndian, BinaryBigEndian };

// The PLY scalar types; each has two spellings (`uchar` and `uint8`, `float` and `float32`).
enum class PlyType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

std::size_t plyTypeSize(PlyType type);
// The classic spelling (char, uchar, short, ushort, int, uint, float, double), for messages.
const char* plyTypeName(PlyType type);
bool plyTypeIsInteger(PlyType type);

struct PlyProperty {
    std::string name;
    PlyType type = PlyType::Float32;   // the value's, or each list entry's
    std::optional<PlyType> countType;  // a list's count; none for a scalar
    bool isList() const { return countType.has_value(); }
};

struct PlyElement {
    std::string name;
    std::uint64_t count = 0;
    std::vector<PlyProperty> properties;
    int headerLine = 0;  // its `element` line, for messages

    // The index of the property of that name, if the element has it.
    std::optional<std::size_t> find(std::string_view property) const;
};

struct PlyHeader {
    PlyFormat format = PlyFormat::Ascii;
    std::vector<PlyElement> elements;
    std::size_t dataStart = 0;  // the first byte after the `end_header` line
    int lineCount = 0;          // lines of the header, `end_header` included
};

// Throws BuildError ("cloth.mesh") naming `fileName`, the header line and what it expected:
// a first line that is not `ply`, no `format` line or a second one, a malformed `element` or
// `property` line, an unknown type, a list counted by a non-integer type, an element or a
// property declared twice, a `property` line before any element, no `end_header`.
PlyHeader readPlyHeader(std::string_view bytes, const std::string& fileName);

}  // namespace weft
