#include "PlyReader.h"

#include "MeshFiles.h"
#include "PlyAsciiItems.h"
#include "PlyBinaryItems.h"
#include "PlyHeader.h"

#include <weft/ClothBuilder.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>

namespace weft {

namespace {

// What a vertex property means to a cloth. Names as assimp's PLY reader took them.
enum class VertexRole { None, X, Y, Z, Red, Green, Blue, Alpha, U, V };

VertexRole vertexRole(const std::string& name) {
    struct Named {
        const char* name;
        VertexRole role;
    };
    static constexpr Named roles[] = {
        {"x", VertexRole::X},         {"y", VertexRole::Y},         {"z", VertexRole::Z},
        {"red", VertexRole::Red},     {"r", VertexRole::Red},       {"green", VertexRole::Green},
        {"g", VertexRole::Green},     {"blue", VertexRole::Blue},   {"b", VertexRole::Blue},
        {"alpha", VertexRole::Alpha}, {"u", VertexRole::U},         {"s", VertexRole::U},
        {"tx", VertexRole::U},        {"texture_u", VertexRole::U}, {"v", VertexRole::V},
        {"t", VertexRole::V},         {"ty", VertexRole::V},        {"texture_v", VertexRole::V},
    };
    for (const Named& named : roles)
        if (name == named.name) return named.role;
    return VertexRole::None;
}

constexpr std::size_t kRoles = std::size_t(VertexRole::V) + 1;

// A value in single precision: a double beyond float's range becomes an infinity (refused
// where the value counts) rather than the undefined behaviour of a plain conversion.
float singlePrecision(double value) {
    if (std::isnan(value)) return std::numeric_limits<float>::quiet_NaN();
    const float infinity = std::numeric_limits<float>::infinity();
    if (value > double(std::numeric_limits<float>::max())) return infinity;
    if (value < -double(std::numeric_limits<float>::max())) return -infinity;
    return float(value);
}

// A colour channel as assimp's PLY reader scaled it (NormalizeColorValue), in float as it
// computed it, so that the colours, and the vertices a colour selects, stay what they were.
float colorChannel(double value, PlyType type) {
    switch (type) {
    case PlyType::Float32:
    case PlyType::Float64: return singlePrecision(value);
    case PlyType::UInt8: return float(value) / 255.0f;
    case PlyType::Int8: return float(int(value) + 127) / 255.0f;
    case PlyType::UInt16: return float(value) / 65535.0f;
    case PlyType::Int16: return float(int(value) + 32767) / 65535.0f;
    case PlyType::UInt32: return float(value) / float(0xFFFFFFFFu);
    case PlyType::Int32: return float(int(value)) / 255.0f + 0.5f;
    }
    return 0.0f;
}

std::string vectorText(const float* v, int n) {
    std::ostringstream out;
    out << "(";
    for (int k = 0; k < n; ++k) out << (k ? ", " : "") << v[k];
    out << ")";
    return out.str();
}

// The first corner of a quad to fan from: its concave corner if it has one, as assimp's
// Triangulate finds it (the two angles at a corner to the other corners summing to more than
// pi), so that a concave quad's two triangles stay inside it.
int quadFanStart(const std::array<Vec3, 4>& q) {
    for (int i = 0; i < 4; ++i) {
        const Vec3 left = (q[(i + 3) % 4] - q[i]).normalized();
        const Vec3 diagonal = (q[(i + 2) % 4] - q[i]).normalized();
        const Vec3 right = (q[(i + 1) % 4] - q[i]).normalized();
        const float angle = std::acos(left.dot(diagonal)) + std::acos(right.dot(diagonal));
        if (angle > std::numbers::pi_v<float>) return i;
    }
    return 0;
}

class Reader {
public:
    Reader(std::string bytes, std::string fileName)
        : bytes_(std::move(bytes)), fileName_(std::move(fileName)) {}

    PlyMesh read() {
        header_ = readPlyHeader(bytes_, fileName_);
        findVertexRoles();
        findFaceCorners();
        if (header_.format == PlyFormat::Ascii) {
            PlyAsciiItems items(bytes_, header_.dataStart, header_.lineCount, fileName_);
            readData(items);
        } else {
            PlyBinaryItems items(bytes_, header_.dataStart,
                                 header_.format == PlyFormat::BinaryBigEndian, fileName_);
            readData(items);
        }
        triangulate();
        return std::move(mesh_);
    }

private:
    [[noreturn]] void fail(const std::string& what) const {
        throw BuildError("cloth.mesh", "mesh file '" + fileName_ + "': " + what);
    }

    void findVertexRoles() {
        for (std::size_t e = 0; e < header_.elements.size(); ++e)
            if (header_.elements[e].name == "vertex") vertexElement_ = e;
        if (!vertexElement_) fail("the PLY header declares no `element vertex`");
        const PlyElement& vertex = header_.elements[*vertexElement_];
        if (vertex.count >= std::uint64_t(std::numeric_limits<Index>::max()))
            fail("element 'vertex' declares " + std::to_string(vertex.count) +
                 " vertices; a cloth has fewer than " +
                 std::to_string(std::numeric_limits<Index>::max()));
        roles_.assign(vertex.properties.size(), VertexRole::None);
        for (std::size_t k = 0; k < vertex.properties.size(); ++k) {
            const PlyProperty& p = vertex.properties[k];
            const VertexRole role = vertexRole(p.name);
            if (role == VertexRole::None) continue;
            if (p.isList())
                fail("the vertex property '" + shownWord(p.name) +
                     "' (element 'vertex', PLY header line " + std::to_string(vertex.headerLine) +
                     ") is a list; it must be one number");
            roles_[k] = role;
            hasRole_[std::size_t(role)] = true;
        }
        for (const auto& [role, name] :
             {std::pair{VertexRole::X, "x"}, std::pair{VertexRole::Y, "y"},
              std::pair{VertexRole::Z, "z"}})
            if (!hasRole_[std::size_t(role)])
                fail(std::string("element 'vertex' has no property '") + name +
                     "' (a vertex needs x, y and z)");
    }

    void findFaceCorners() {
        for (std::size_t e = 0; e < header_.elements.size(); ++e) {
            const PlyElement& face = header_.elements[e];
            if (face.name != "face") continue;
            faceElement_ = e;
            const auto indices = face.find("vertex_indices");
            const auto index = face.find("vertex_index");
            if (indices && index)
                fail("element 'face' has both `vertex_indices` and `vertex_index`: which lists "
                     "the corners?");
            cornerProperty_ = indices ? indices : index;
            if (face.count > 0 && !cornerProperty_)
                fail("element 'face' has no `property list ... vertex_indices` (or "
                     "vertex_index): its faces have no corners");
            if (cornerProperty_ && !face.properties[*cornerProperty_].isList())
                fail("the face property '" + face.properties[*cornerProperty_].name +
                     "' is one number; it must be a list of the face's corners");
            if (cornerProperty_ && !plyTypeIsInteger(face.properties[*cornerProperty_].type))
                fail("the face property '" + face.properties[*cornerProperty_].name + "' holds " +
                     plyTypeName(face.properties[*cornerProperty_].type) +
                     " values; vertex numbers are integers");
        }
    }

    // Before anything is allocated for an element: its items must fit in what is left.
    template <class Items>
    void checkCount(const PlyElement& e, const Items& items) const {
        if (e.count == 0) return;
        // Items of no property take no bytes: nothing would bound their number.
        if (e.properties.empty())
            fail("element '" + shownWord(e.name) + "' declares " + std::to_string(e.count) +
                 " instances and no property");
        const std::uint64_t least = items.leastBytesPerItem(e);
        const std::uint64_t fit = items.itemsThatFit(least);
        if (e.count > fit)
            fail("element '" + shownWord(e.name) + "' (PLY header line " +
                 std::to_string(e.headerLine) + ") declares " + std::to_string(e.count) +
                 (e.count == 1 ? " item" : " items") + ", and the " +
                 std::to_string(items.bytesLeft()) + " bytes of data left hold at most " +
                 std::to_string(fit) + " (each takes at least " + std::to_string(least) +
                 " bytes)");
    }

    template <class Items>
    void readData(Items& items) {
        for (std::size_t e = 0; e < header_.elements.size(); ++e) {
            const PlyElement& element = header_.elements[e];
            checkCount(element, items);
            if (e == vertexElement_) {
                readVertices(element, items);
            } else if (e == faceElement_) {
                readFaces(element, items);
            } else {
                for (std::uint64_t n = 0; n < element.count; ++n) {
                    items.begin(element, n);
                    for (const PlyProperty& p : element.properties) skip(p, items);
                    items.end();
                }
            }
        }
    }

    template <class Items>
    void skip(const PlyProperty& p, Items& items) {
        if (!p.isList()) {
            items.value(p, p.type);
            return;
        }
        const std::uint64_t entries = items.listCount(p);
        for (std::uint64_t k = 0; k < entries; ++k) items.value(p, p.type);
    }

    template <class Items>
    void readVertices(const PlyElement& element, Items& items) {
        const auto has = [&](VertexRole role) { return hasRole_[std::size_t(role)]; };
        // Assimp gave the vertices colours when any channel was there, alpha alone too.
        const bool colors = has(VertexRole::Red) || has(VertexRole::Green) ||
                            has(VertexRole::Blue) || has(VertexRole::Alpha);
        const bool uvs = has(VertexRole::U) || has(VertexRole::V);
        mesh_.positions.reserve(element.count);
        if (colors) mesh_.colors.reserve(element.count);
        if (uvs) mesh_.uvs.reserve(element.count);
        for (std::uint64_t n = 0; n < element.count; ++n) {
            items.begin(element, n);
            std::array<double, kRoles> value{};
            std::array<PlyType, kRoles> type{};
            for (std::size_t k = 0; k < element.properties.size(); ++k) {
                const PlyProperty& p = element.properties[k];
                if (roles_[k] == VertexRole::None) {
                    skip(p, items);
                    continue;
                }
                value[std::size_t(roles_[k])] = items.value(p, p.type);
                type[std::size_t(roles_[k])] = p.type;
            }
            items.end();
            const auto at = [&](VertexRole role) { return value[std::size_t(role)]; };
            const float position[3] = {singlePrecision(at(VertexRole::X)),
                                       singlePrecision(at(VertexRole::Y)),
                                       singlePrecision(at(VertexRole::Z))};
            requireFinite(items, "position", position, 3);
            mesh_.positions.emplace_back(position[0], position[1], position[2]);
            if (colors) {
                float color[3] = {};
                for (const VertexRole role : {VertexRole::Red, VertexRole::Green, VertexRole::Blue})
                    if (has(role))
                        color[int(role) - int(VertexRole::Red)] =
                            colorChannel(at(role), type[std::size_t(role)]);
                requireFinite(items, "colour", color, 3);
                mesh_.colors.emplace_back(color[0], color[1], color[2]);
            }
            if (uvs) {
                const float uv[2] = {singlePrecision(at(VertexRole::U)),
                                     singlePrecision(at(VertexRole::V))};
                requireFinite(items, "texture coordinate", uv, 2);
                mesh_.uvs.emplace_back(uv[0], uv[1]);
            }
        }
    }

    template <class Items>
    void requireFinite(const Items& items, const char* what, const float* v, int n) const {
        for (int k = 0; k < n; ++k)
            if (!std::isfinite(v[k]))
                fail(items.where() + ": the " + what + " " + vectorText(v, n) +
                     " is not finite (as single-precision floats)");
    }

    template <class Items>
    void readFaces(const PlyElement& element, Items& items) {
        const std::uint64_t vertexCount = header_.elements[*vertexElement_].count;
        polygonStarts_.reserve(element.count + 1);
        for (std::uint64_t n = 0; n < element.count; ++n) {
            items.begin(element, n);
            polygonStarts_.push_back(corners_.size());
            for (std::size_t k = 0; k < element.properties.size(); ++k) {
                const PlyProperty& p = element.properties[k];
                if (k != cornerProperty_) {
                    skip(p, items);
                    continue;
                }
                const std::uint64_t entries = items.listCount(p);
                for (std::uint64_t c = 0; c < entries; ++c) {
                    const double vertex = items.value(p, p.type);
                    if (vertex < 0 || vertex >= double(vertexCount))
                        fail(items.where() + ": corner " + std::to_string(c) + " is vertex " +
                             std::to_string(std::int64_t(vertex)) + ", and the file has " +
                             std::to_string(vertexCount) + " vertices (0 to " +
                             std::to_string(std::int64_t(vertexCount) - 1) + ")");
                    corners_.push_back(std::uint32_t(vertex));
                }
            }
            items.end();
        }
        polygonStarts_.push_back(corners_.size());
    }

    void triangulate() {
        for (std::size_t f = 0; f + 1 < polygonStarts_.size(); ++f) {
            const std::uint32_t* corner = corners_.data() + polygonStarts_[f];
            const std::size_t count = polygonStarts_[f + 1] - polygonStarts_[f];
            if (count < 3) continue;
            int start = 0;
            if (count == 4) {
                std::array<Vec3, 4> quad;
                for (int k = 0; k < 4; ++k) quad[k] = mesh_.positions[corner[k]];
                start = quadFanStart(quad);
            }
            for (std::size_t k = 1; k + 1 < count; ++k)
                mesh_.triangles.push_back({corner[start], corner[(start + k) % count],
                                           corner[(start + k + 1) % count]});
        }
    }

    std::string bytes_;
    std::string fileName_;
    PlyHeader header_;
    std::optional<std::size_t> vertexElement_, faceElement_, cornerProperty_;
    std::vector<VertexRole> roles_;  // per property of the vertex element
    std::array<bool, kRoles> hasRole_{};
    std::vector<std::uint32_t> corners_;      // every face's corners, face after face
    std::vector<std::size_t> polygonStarts_;  // where each face's corners start, then the end
    PlyMesh mesh_;
};

}  // namespace

bool looksLikePly(const std::filesystem::path& file) {
    if (hasExtension(file, ".ply")) return true;
    std::ifstream in(file, std::ios::binary);
    char magic[4] = {};
    in.read(magic, 4);
    // Assimp takes `PLY` too.
    auto lower = [](char c) {
        return static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    };
    return in.gcount() == 4 && lower(magic[0]) == 'p' && lower(magic[1]) == 'l' &&
           lower(magic[2]) == 'y' && (magic[3] == '\n' || magic[3] == '\r');
}

PlyMesh readPly(const std::filesystem::path& file) {
    return Reader(readFileBytes(file), file.string()).read();
}

}  // namespace weft
