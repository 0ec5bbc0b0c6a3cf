#include "PlyLayout.h"

#include <weft/ClothBuilder.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace weft {

namespace {

struct Property {
    std::size_t size = 0;       // bytes of the value, or of each list entry
    std::size_t countSize = 0;  // bytes of a list's count; 0 for a scalar
    bool corners = false;       // a face's vertex list, which assimp triangulates
    std::string name;
};

struct Element {
    std::string name;
    std::uint64_t count = 0;
    std::vector<Property> properties;
};

enum class Format { Ascii, BinaryLittle, BinaryBig };

// Bytes that end a line for assimp's PLY reader besides \n and \r.
constexpr std::string_view kLineBreakers("\0\f", 2);

// The PLY scalar types, with the size-suffixed spellings that some writers use.
std::size_t typeSize(std::string_view type) {
    static const std::map<std::string_view, std::size_t> sizes = {
        {"char", 1},  {"uchar", 1},   {"int8", 1},   {"uint8", 1},  {"short", 2}, {"ushort", 2},
        {"int16", 2}, {"uint16", 2},  {"int", 4},    {"uint", 4},   {"int32", 4}, {"uint32", 4},
        {"float", 4}, {"float32", 4}, {"double", 8}, {"float64", 8}};
    const auto found = sizes.find(type);
    return found == sizes.end() ? 0 : found->second;
}

// Words as assimp's PLY reader splits them: at spaces and tabs only (a vertical tab is part
// of a word, so that `end_header\v` is no end of the header), \r ending the line.
unsigned char uchar(char c) { return static_cast<unsigned char>(c); }

// The element names that assimp's PLY reader knows (PlyParser.cpp, ParseSemantic).
bool knownElement(std::string_view name) {
    for (const char* known : {"vertex", "face", "tristrips", "edge", "material", "TextureFile"})
        if (name == known) return true;
    return false;
}

// Assimp reads a real's digits before the point into 64 bits; when they overflow, it leaves
// its read position at the start of the number, so that the same digits are read again as
// the next value (a list's count, say, of billions).
bool integerPartOverflows(std::string_view token) {
    if (!token.empty() && (token[0] == '-' || token[0] == '+')) token.remove_prefix(1);
    std::uint64_t value = 0;
    return std::from_chars(token.data(), token.data() + token.size(), value).ec ==
           std::errc::result_out_of_range;
}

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

class Layout {
public:
    Layout(const std::filesystem::path& file, std::string bytes)
        : name_(file.string()), bytes_(std::move(bytes)) {}

    void check() {
        readHeader();
        if (format_ == Format::Ascii)
            walkAscii();
        else
            walkBinary();
    }

private:
    [[noreturn]] void fail(const std::string& what) const {
        throw BuildError("cloth.mesh", "mesh file '" + name_ + "': " + what);
    }

    void readHeader() {
        std::size_t at = 0;
        int lineNumber = 0;
        bool formatSeen = false;
        bool propertiesOpen = false;  // `property` lines still belong to the last element
        while (true) {
            if (at >= bytes_.size())
                fail("the PLY header has no `end_header` line (a PLY file's header ends there)");
            const std::size_t end = std::min(bytes_.find('\n', at), bytes_.size());
            const std::string_view line(bytes_.data() + at, end - at);
            at = end + 1;
            ++lineNumber;
            const std::string where = "PLY header line " + std::to_string(lineNumber);
            // Assimp ends a line at any of them, so that one line of the file would be two
            // of its; no PLY writer puts them in text.
            if (line.find_first_of(kLineBreakers) != std::string_view::npos)
                fail(where + " contains a NUL or form feed byte");
            // Assimp does not see `end_header` after a carriage return at the start of its
            // line, and goes on reading the header past the end of the file.
            if (!line.empty() && line.front() == '\r')
                fail(where + " starts with a carriage return");
            const auto w = words(line);
            if (lineNumber == 1) {
                if (w.size() != 1 || w[0] != "ply") fail("the first line is not `ply`");
                continue;
            }
            // Assimp reads an element's `property` lines up to the first other line (a line
            // of spaces, a comment, anything but an empty line) and skips the `property`
            // lines after it until the next element: its layout of the data, walked here.
            const bool property = !w.empty() && w[0] == "property";
            if (!property && !(line.empty() || line == "\r")) propertiesOpen = false;
            if (w.empty()) continue;
            if (w[0] == "end_header") {
                if (!formatSeen) fail("the PLY header has no `format` line");
                // Assimp creates every instance, reading nothing for each: billions of them
                // take its memory and time whatever the file's size.
                for (const Element& e : elements_) {
                    if (e.count > 0 && e.properties.empty())
                        fail("element '" + e.name + "' declares " + std::to_string(e.count) +
                             " instances and no property");
                    // A face element without its corner list makes assimp ask for 32 GiB.
                    const auto corners = [](const Property& p) { return p.corners; };
                    if (e.name == "face" && e.count > 0 &&
                        std::none_of(e.properties.begin(), e.properties.end(), corners))
                        fail("element 'face' has no `property list ... vertex_indices` (or "
                             "vertex_index): its faces have no corners");
                }
                body_ = std::min(at, bytes_.size());
                return;
            }
            if (w[0] == "format") {
                if (formatSeen) fail(where + ": a second `format` line");
                if (w.size() != 3 || w[2] != "1.0")
                    fail(where + ": expected `format ascii|binary_little_endian|"
                                 "binary_big_endian 1.0`");
                if (w[1] == "ascii")
                    format_ = Format::Ascii;
                else if (w[1] == "binary_little_endian")
                    format_ = Format::BinaryLittle;
                else if (w[1] == "binary_big_endian")
                    format_ = Format::BinaryBig;
                else
                    fail(where + ": unknown format '" + std::string(w[1]) + "'");
                formatSeen = true;
            } else if (w[0] == "element") {
                std::uint64_t count = 0;
                const auto last = w.size() == 3 ? w[2].data() + w[2].size() : nullptr;
                // A count too large for 64 bits is refused too: from_chars leaves it 0, and
                // assimp would read it wrapped round to some other large number.
                const auto read = w.size() == 3 ? std::from_chars(w[2].data(), last, count)
                                                : std::from_chars_result{};
                if (w.size() != 3 || read.ptr != last || read.ec != std::errc())
                    fail(where + ": expected `element NAME COUNT` with a count >= 0 that "
                                 "64 bits hold");
                // Assimp reads the count of an element it does not know from the start of
                // its name (`element camera 1` has 0 instances, `element 9999999 1` has
                // 9999999), so that it reads the data of that element as the next one's.
                if (!knownElement(w[1]) && (count > 0 || std::isdigit(uchar(w[1][0]))))
                    fail(where + ": element '" + std::string(w[1]) +
                         "' is not one that assimp reads (vertex, face, tristrips, edge, "
                         "material); it can only be declared empty");
                // Assimp keeps one list per known element: a second `element face` makes it
                // free memory it never allocated.
                for (const Element& e : elements_)
                    if (e.name == w[1])
                        fail(where + ": element '" + e.name + "' is declared a second time");
                elements_.push_back({std::string(w[1]), count, {}});
                propertiesOpen = true;
            } else if (property) {
                if (!propertiesOpen) continue;
                Property p;
                if (w.size() == 5 && w[1] == "list") {
                    p.corners = elements_.back().name == "face" &&
                                (w[4] == "vertex_indices" || w[4] == "vertex_index");
                    p.countSize = typeSize(w[2]);
                    p.size = typeSize(w[3]);
                    if (p.countSize == 0 || p.size == 0)
                        fail(where + ": unknown type in `property list " + std::string(w[2]) + " " +
                             std::string(w[3]) + "`");
                    if (w[2].find("float") != w[2].npos || w[2] == "double")
                        fail(where + ": a list's count is " + std::string(w[2]) +
                             "; it must be an integer type");
                } else if (w.size() == 3) {
                    p.size = typeSize(w[1]);
                    if (p.size == 0) fail(where + ": unknown type '" + std::string(w[1]) + "'");
                } else {
                    fail(where + ": expected `property TYPE NAME` or `property list COUNT_TYPE "
                                 "TYPE NAME`");
                }
                p.name = std::string(w.back());
                elements_.back().properties.push_back(p);
            }
            // Any other line (a comment, `obj_info`, an old exporter's `Created by Blender3D
            // 247 ...`) assimp skips, and so does this check.
        }
    }

    [[noreturn]] void shortData(const Element& e, std::uint64_t instance) const {
        fail("the data ends in " + e.name + " " + std::to_string(instance) + " of the " +
             std::to_string(e.count) + " that the PLY header declares");
    }

    // Assimp's triangulation stops the program (a failed assertion) on a face without
    // corners; faces of one or two corners are points and lines, which it skips.
    void checkCorners(const Property& p, std::uint64_t corners, std::uint64_t face) const {
        if (p.corners && corners == 0)
            fail("face " + std::to_string(face) +
                 " has no corners (its vertex count is 0 or not a whole number)");
    }

    // A list's count, read as the header's type says; negative counts are refused.
    std::uint64_t binaryCount(std::size_t at, std::size_t size) const {
        unsigned char b[8] = {};
        std::memcpy(b, bytes_.data() + at, size);
        if (format_ == Format::BinaryBig) std::reverse(b, b + size);
        std::uint64_t value = 0;
        for (std::size_t k = size; k-- > 0;) value = (value << 8) | b[k];
        // A signed count type reads the high bit as a sign; any such count is refused below
        // as larger than the data, which it is once read unsigned.
        return value;
    }

    void walkBinary() const {
        std::uint64_t at = body_;
        const std::uint64_t size = bytes_.size();
        for (const Element& e : elements_) {
            if (e.properties.empty()) continue;  // zero bytes per instance
            for (std::uint64_t n = 0; n < e.count; ++n) {
                for (const Property& p : e.properties) {
                    if (p.countSize == 0) {
                        if (size - at < p.size) shortData(e, n);
                        at += p.size;
                        continue;
                    }
                    if (size - at < p.countSize) shortData(e, n);
                    const std::uint64_t entries = binaryCount(std::size_t(at), p.countSize);
                    at += p.countSize;
                    checkCorners(p, entries, n);
                    if (entries > (size - at) / p.size) shortData(e, n);
                    at += entries * p.size;
                }
            }
        }
    }

    // Assimp reads an ASCII instance per line (empty lines skipped) and fills whatever a
    // line lacks with zeros; a line must be there for each instance, or assimp goes on
    // reading at the end of the file for every one that is missing.
    void walkAscii() const {
        const std::string_view data = std::string_view(bytes_).substr(body_);
        if (const std::size_t bad = data.find_first_of(kLineBreakers); bad != data.npos)
            fail("the ASCII data contains a NUL or form feed byte (at byte " +
                 std::to_string(body_ + bad) + ")");
        std::size_t at = 0;
        std::string_view line;
        // Lines end at \n or \r (so \r\n too); empty lines are skipped, as assimp does.
        auto nextLine = [&]() -> bool {
            while (at < data.size()) {
                const std::size_t end = std::min(data.find_first_of("\r\n", at), data.size());
                line = data.substr(at, end - at);
                at = end + 1;
                if (line.find_first_not_of(" \t") != std::string_view::npos) return true;
            }
            line = {};
            return false;
        };
        for (const Element& e : elements_) {
            if (e.properties.empty()) continue;
            for (std::uint64_t n = 0; n < e.count; ++n) {
                if (!nextLine()) shortData(e, n);
                const auto tokens = words(line);
                for (const std::string_view token : tokens)
                    if (integerPartOverflows(token))
                        fail(e.name + " " + std::to_string(n) + ": the number '" +
                             std::string(token.substr(0, 40)) + (token.size() > 40 ? "..." : "") +
                             "' has more digits before its point than 64 bits hold");
                std::size_t t = 0;
                for (const Property& p : e.properties) {
                    if (p.countSize == 0) {
                        ++t;
                        continue;
                    }
                    // Assimp reserves room for the count it reads, whatever the line holds:
                    // a count past what the line holds could ask for gigabytes.
                    // A count missing from its line is not read as 0 by assimp in every case:
                    // the fuzzer found a file (a list in the vertex element, a line ending in a
                    // space before its count) that makes assimp ask for 32 GiB.
                    if (t >= tokens.size())
                        fail(e.name + " " + std::to_string(n) +
                             ": the line ends before the count "
                             "of its list '" +
                             p.name + "'");
                    std::uint64_t entries = 0;
                    {
                        const std::string_view token = tokens[t];
                        // Assimp reads the leading digits ("12x" is 12, "x" is 0).
                        const auto read =
                            std::from_chars(token.data(), token.data() + token.size(), entries);
                        if (read.ptr == token.data()) entries = 0;
                        if (read.ec == std::errc::result_out_of_range ||
                            entries > tokens.size() - t - 1)
                            fail(e.name + " " + std::to_string(n) + " announces a list of " +
                                 std::string(token) + " values and then gives " +
                                 std::to_string(tokens.size() - t - 1) + " on its line");
                    }
                    ++t;
                    checkCorners(p, entries, n);
                    t += std::size_t(entries);
                }
            }
        }
    }

    std::string name_;
    std::string bytes_;
    Format format_ = Format::Ascii;
    std::vector<Element> elements_;
    std::size_t body_ = 0;  // first byte after the header
};

std::string readAll(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace

bool looksLikePly(const std::filesystem::path& file) {
    std::string extension = file.extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (extension == ".ply") return true;
    std::ifstream in(file, std::ios::binary);
    char magic[4] = {};
    in.read(magic, 4);
    return in.gcount() == 4 && std::memcmp(magic, "ply", 3) == 0 &&
           (magic[3] == '\n' || magic[3] == '\r');
}

void checkPlyLayout(const std::filesystem::path& file) { Layout(file, readAll(file)).check(); }

}  // namespace weft
