#include "PlyHeader.h"

#include <weft/ClothBuilder.h>

#include <algorithm>
#include <charconv>
#include <system_error>
#include <utility>

namespace weft {

namespace {

struct TypeSpelling {
    std::string_view name;
    PlyType type;
};

constexpr TypeSpelling kTypeSpellings[] = {
    {"char", PlyType::Int8},       {"int8", PlyType::Int8},       {"uchar", PlyType::UInt8},
    {"uint8", PlyType::UInt8},     {"short", PlyType::Int16},     {"int16", PlyType::Int16},
    {"ushort", PlyType::UInt16},   {"uint16", PlyType::UInt16},   {"int", PlyType::Int32},
    {"int32", PlyType::Int32},     {"uint", PlyType::UInt32},     {"uint32", PlyType::UInt32},
    {"float", PlyType::Float32},   {"float32", PlyType::Float32}, {"double", PlyType::Float64},
    {"float64", PlyType::Float64},
};

std::optional<PlyType> typeNamed(std::string_view name) {
    for (const TypeSpelling& spelling : kTypeSpellings)
        if (spelling.name == name) return spelling.type;
    return std::nullopt;
}

// Header words are separated by spaces and tabs; a \r before the \n (a file written with
// Windows line ends) separates too.
std::vector<std::string_view> words(std::string_view line) {
    auto separator = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
    std::vector<std::string_view> out;
    std::size_t k = 0;
    while (k < line.size()) {
        while (k < line.size() && separator(line[k])) ++k;
        const std::size_t begin = k;
        while (k < line.size() && !separator(line[k])) ++k;
        if (k > begin) out.push_back(line.substr(begin, k - begin));
    }
    return out;
}

constexpr const char* kTypeList =
    "char, uchar, short, ushort, int, uint, float, double, or int8 ... float64";

class HeaderReader {
public:
    HeaderReader(std::string_view bytes, const std::string& fileName)
        : bytes_(bytes), fileName_(fileName) {}

    PlyHeader read() {
        std::size_t at = 0;
        bool formatSeen = false;
        while (true) {
            if (at >= bytes_.size())
                fail("the PLY header has no `end_header` line (a PLY file's header ends there)");
            const std::size_t end = std::min(bytes_.find('\n', at), bytes_.size());
            const std::string_view line = bytes_.substr(at, end - at);
            at = end + 1;
            ++line_;
            const auto w = words(line);
            if (line_ == 1) {
                if (w.size() != 1 || w[0] != "ply") fail("the first line is not `ply`");
                continue;
            }
            if (w.empty()) continue;
            if (w[0] == "end_header") {
                if (!formatSeen) fail("the PLY header has no `format` line");
                header_.dataStart = std::min(at, bytes_.size());
                header_.lineCount = line_;
                return std::move(header_);
            }
            if (w[0] == "format") {
                if (formatSeen) fail(where() + ": a second `format` line");
                readFormat(w);
                formatSeen = true;
            } else if (w[0] == "element") {
                readElement(w);
            } else if (w[0] == "property") {
                readProperty(w);
            }
            // Anything else (`comment`, `obj_info`, an old exporter's own line) says nothing
            // about the data's layout.
        }
    }

private:
    [[noreturn]] void fail(const std::string& what) const {
        throw BuildError("cloth.mesh", "mesh file '" + fileName_ + "': " + what);
    }

    std::string where() const { return "PLY header line " + std::to_string(line_); }

    void readFormat(const std::vector<std::string_view>& w) {
        if (w.size() != 3 || w[2] != "1.0")
            fail(where() + ": expected `format ascii|binary_little_endian|binary_big_endian 1.0`");
        if (w[1] == "ascii")
            header_.format = PlyFormat::Ascii;
        else if (w[1] == "binary_little_endian")
            header_.format = PlyFormat::BinaryLittleEndian;
        else if (w[1] == "binary_big_endian")
            header_.format = PlyFormat::BinaryBigEndian;
        else
            fail(where() + ": unknown format '" + shownWord(w[1]) + "'");
    }

    void readElement(const std::vector<std::string_view>& w) {
        std::uint64_t count = 0;
        const char* last = w.size() == 3 ? w[2].data() + w[2].size() : nullptr;
        const auto read =
            w.size() == 3 ? std::from_chars(w[2].data(), last, count) : std::from_chars_result{};
        if (w.size() != 3 || read.ptr != last || read.ec != std::errc())
            fail(where() + ": expected `element NAME COUNT` with a count >= 0 that 64 bits hold");
        // Which of two elements of one name would be the vertices? Neither guess is safe.
        for (const PlyElement& e : header_.elements)
            if (e.name == w[1])
                fail(where() + ": element '" + shownWord(e.name) + "' is declared a second time");
        header_.elements.push_back({std::string(w[1]), count, {}, line_});
    }

    void readProperty(const std::vector<std::string_view>& w) {
        if (header_.elements.empty()) fail(where() + ": a `property` line before any `element`");
        PlyProperty p;
        if (w.size() == 5 && w[1] == "list") {
            const auto count = typeNamed(w[2]);
            const auto entry = typeNamed(w[3]);
            if (!count || !entry)
                fail(where() + ": unknown type in `property list " + shownWord(w[2]) + " " +
                     shownWord(w[3]) + "` (the types are " + kTypeList + ")");
            if (!plyTypeIsInteger(*count))
                fail(where() + ": a list's count is " + shownWord(w[2]) +
                     "; it must be an integer type");
            p.countType = *count;
            p.type = *entry;
        } else if (w.size() == 3 && w[1] != "list") {
            const auto type = typeNamed(w[1]);
            if (!type)
                fail(where() + ": unknown type '" + shownWord(w[1]) + "' (the types are " +
                     kTypeList + ")");
            p.type = *type;
        } else {
            fail(where() +
                 ": expected `property TYPE NAME` or `property list COUNT_TYPE TYPE NAME`");
        }
        p.name = std::string(w.back());
        PlyElement& element = header_.elements.back();
        if (element.find(p.name))
            fail(where() + ": property '" + shownWord(p.name) +
                 "' is declared a second time in "
                 "element '" +
                 shownWord(element.name) + "'");
        element.properties.push_back(std::move(p));
    }

    std::string_view bytes_;
    const std::string& fileName_;
    PlyHeader header_;
    int line_ = 0;
};

}  // namespace

std::size_t plyTypeSize(PlyType type) {
    switch (type) {
    case PlyType::Int8:
    case PlyType::UInt8: return 1;
    case PlyType::Int16:
    case PlyType::UInt16: return 2;
    case PlyType::Int32:
    case PlyType::UInt32:
    case PlyType::Float32: return 4;
    case PlyType::Float64: return 8;
    }
    return 0;
}

const char* plyTypeName(PlyType type) {
    switch (type) {
    case PlyType::Int8: return "char";
    case PlyType::UInt8: return "uchar";
    case PlyType::Int16: return "short";
    case PlyType::UInt16: return "ushort";
    case PlyType::Int32: return "int";
    case PlyType::UInt32: return "uint";
    case PlyType::Float32: return "float";
    case PlyType::Float64: return "double";
    }
    return "?";
}

bool plyTypeIsInteger(PlyType type) { return type != PlyType::Float32 && type != PlyType::Float64; }

std::optional<std::size_t> PlyElement::find(std::string_view property) const {
    for (std::size_t k = 0; k < properties.size(); ++k)
        if (properties[k].name == property) return k;
    return std::nullopt;
}

PlyHeader readPlyHeader(std::string_view bytes, const std::string& fileName) {
    return HeaderReader(bytes, fileName).read();
}

}  // namespace weft
