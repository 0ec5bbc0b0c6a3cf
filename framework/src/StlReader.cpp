#include "StlReader.h"

#include "MeshFileWords.h"
#include "MeshFiles.h"

#include <weft/ClothBuilder.h>

#include <cctype>
#include <cstring>
#include <optional>
#include <string_view>

namespace weft {

namespace {

constexpr std::size_t kBinaryHeaderBytes = 84;  // 80 bytes of text, then the facet count
constexpr std::size_t kBinaryFacetBytes = 50;   // normal, three corners, attribute bytes

float littleEndianFloat(const char* bytes) {
    const std::uint32_t bits = littleEndian32(bytes);
    float value;
    std::memcpy(&value, &bits, sizeof value);
    return value;
}

// The facet count of bytes 80 to 83, when the file is long enough to have one.
std::optional<std::uint64_t> binaryFacetCount(std::string_view bytes) {
    if (bytes.size() < kBinaryHeaderBytes) return std::nullopt;
    return littleEndian32(bytes.data() + 80);
}

bool isBinary(std::string_view bytes) {
    const auto facets = binaryFacetCount(bytes);
    return facets && kBinaryHeaderBytes + *facets * kBinaryFacetBytes == bytes.size();
}

// Why the file is no binary STL, for a message about a file that is no ASCII one either:
// "its bytes 80 to 83 give 12 facets, which take 684 bytes, and the file has 700".
std::string notBinaryText(std::string_view bytes) {
    const auto facets = binaryFacetCount(bytes);
    if (!facets)
        return "a binary STL has at least 84 bytes and the file has " +
               std::to_string(bytes.size());
    return "its bytes 80 to 83 give " + std::to_string(*facets) + " facets, which take " +
           std::to_string(kBinaryHeaderBytes + *facets * kBinaryFacetBytes) +
           " bytes as binary STL, and the file has " + std::to_string(bytes.size());
}

class BinaryStl {
public:
    BinaryStl(std::string_view bytes, const std::string& fileName)
        : bytes_(bytes), fileName_(fileName) {}

    StlMesh read() {
        StlMesh mesh;
        const std::uint64_t facets = *binaryFacetCount(bytes_);
        mesh.solids.emplace_back();
        mesh.corners.reserve(3 * facets);
        mesh.solidOfFacet.assign(facets, 0);
        for (std::uint64_t f = 0; f < facets; ++f) {
            const std::size_t at = kBinaryHeaderBytes + f * kBinaryFacetBytes;
            for (int k = 0; k < 3; ++k) {
                const char* corner = bytes_.data() + at + 12 * (k + 1);
                const Vec3 p(littleEndianFloat(corner), littleEndianFloat(corner + 4),
                             littleEndianFloat(corner + 8));
                if (!p.allFinite())
                    throw BuildError("cloth.mesh",
                                     "mesh file '" + fileName_ + "' (binary STL): corner " +
                                         std::to_string(k + 1) + " of facet " +
                                         std::to_string(f + 1) + " (byte " +
                                         std::to_string(at + 12 * (k + 1)) + ") is not finite");
                mesh.corners.push_back(p);
            }
        }
        return mesh;
    }

private:
    std::string_view bytes_;
    const std::string& fileName_;
};

class AsciiStl {
public:
    AsciiStl(std::string_view bytes, const std::string& fileName)
        : bytes_(bytes), fileName_(fileName) {}

    StlMesh read() {
        skipSpaces();
        do {
            readSolid();
            skipSpaces();
        } while (at_ < bytes_.size());
        return std::move(mesh_);
    }

private:
    // A keyword matches in any case: `SOLID` and `Facet` are met.
    static bool is(std::string_view word, std::string_view keyword) {
        if (word.size() != keyword.size()) return false;
        for (std::size_t k = 0; k < word.size(); ++k)
            if (std::tolower(static_cast<unsigned char>(word[k])) != keyword[k]) return false;
        return true;
    }

    static bool isSpace(char c) {
        return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
    }

    void skipSpaces() {
        for (; at_ < bytes_.size() && isSpace(bytes_[at_]); ++at_)
            if (bytes_[at_] == '\n') ++line_;
    }

    // The next word, empty at the end of the file; wordLine_ is its line (at the end of the
    // file, the line where the last word ended).
    std::string_view word() {
        skipSpaces();
        if (at_ == bytes_.size()) {
            wordLine_ = lastLine_;
            return {};
        }
        wordLine_ = line_;
        const std::size_t start = at_;
        while (at_ < bytes_.size() && !isSpace(bytes_[at_])) ++at_;
        lastLine_ = line_;
        return bytes_.substr(start, at_ - start);
    }

    // What is left of the current line, its line end consumed.
    std::string_view restOfLine() {
        const std::size_t start = at_;
        while (at_ < bytes_.size() && bytes_[at_] != '\n') ++at_;
        lastLine_ = line_;
        const std::string_view rest = bytes_.substr(start, at_ - start);
        if (at_ < bytes_.size()) {
            ++at_;
            ++line_;
        }
        return rest;
    }

    [[noreturn]] void fail(const std::string& what) const {
        std::string message = "mesh file '" + fileName_ + "' (ASCII STL): line " +
                              std::to_string(wordLine_) + ": " + what;
        // A binary file whose length does not match its facet count reads as bad ASCII.
        if (isNotText()) message += " (the file is not text; " + notBinaryText(bytes_) + ")";
        throw BuildError("cloth.mesh", message);
    }

    bool isNotText() const {
        for (const char c : bytes_)
            if (static_cast<unsigned char>(c) >= 0x80 || (c < ' ' && !isSpace(c))) return true;
        return false;
    }

    std::string found(std::string_view w) const {
        return w.empty() ? "the end of the file" : "'" + shownWord(w) + "'";
    }

    void expect(std::string_view keyword, const std::string& context) {
        const std::string_view w = word();
        if (!is(w, keyword))
            fail("expected `" + std::string(keyword) + "` " + context + ", found " + found(w));
    }

    double number(const std::string& what) {
        const std::string_view w = word();
        double value = 0;
        if (!parseReal<float>(withoutPlus(w), value))
            fail("expected a number (" + what + "), found " + found(w));
        return value;
    }

    void readSolid() {
        const std::string_view start = word();
        if (!is(start, "solid")) {
            if (!mesh_.solids.empty())
                fail("expected `solid` or nothing after `endsolid`, found " + found(start));
            throw BuildError("cloth.mesh", "mesh file '" + fileName_ +
                                               "' is no STL: an ASCII STL starts with `solid` (" +
                                               found(start) + " here), and " +
                                               notBinaryText(bytes_));
        }
        // Assimp named the solid's node, and so the cloth's vertex group, by its first word.
        std::string_view name = restOfLine();
        const std::size_t first = name.find_first_not_of(" \t\r\f\v");
        name = first == std::string_view::npos ? std::string_view() : name.substr(first);
        name = name.substr(0, name.find_first_of(" \t\r\f\v"));
        mesh_.solids.emplace_back(name);
        const std::string inSolid = "in solid " + std::to_string(mesh_.solids.size());

        for (std::size_t facet = 1;; ++facet) {
            const std::string_view w = word();
            if (is(w, "endsolid")) {
                restOfLine();
                return;
            }
            if (!is(w, "facet"))
                fail("expected `facet normal` or `endsolid` " + inSolid + ", found " + found(w));
            const std::string where = "in facet " + std::to_string(facet) + " " + inSolid;
            expect("normal", "after `facet` " + where);
            for (const char* axis : {"x", "y", "z"})
                number(std::string("the normal's ") + axis + " " + where);
            expect("outer", "after the normal " + where);
            expect("loop", "after `outer` " + where);
            for (int corner = 1; corner <= 3; ++corner) {
                const std::string which = "corner " + std::to_string(corner) + " " + where;
                expect("vertex", "for " + which + " (a facet has three)");
                Vec3 p;
                for (int a = 0; a < 3; ++a)
                    p[a] = float(number(std::string(1, char('x' + a)) + " of " + which));
                if (!p.allFinite()) fail(which + " is not finite");
                mesh_.corners.push_back(p);
            }
            expect("endloop", "after three corners " + where);
            expect("endfacet", where);
            mesh_.solidOfFacet.push_back(std::uint32_t(mesh_.solids.size() - 1));
        }
    }

    std::string_view bytes_;
    const std::string& fileName_;
    std::size_t at_ = 0;
    int line_ = 1;
    int wordLine_ = 1;
    int lastLine_ = 1;
    StlMesh mesh_;
};

}  // namespace

bool looksLikeStl(const std::filesystem::path& file) { return hasExtension(file, ".stl"); }

StlMesh readStl(const std::filesystem::path& file) {
    const std::string bytes = readFileBytes(file);
    const std::string name = file.string();
    if (isBinary(bytes)) return BinaryStl(bytes, name).read();
    return AsciiStl(bytes, name).read();
}

}  // namespace weft
