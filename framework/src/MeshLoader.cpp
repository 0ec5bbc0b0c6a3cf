// Mesh loading: a PLY or STL file through Weft's own readers (PlyReader.h, StlReader.h), any
// other format assimp reads (OBJ, glTF, FBX, ...) through assimp, becomes one welded cloth.
//
// Assimp's JoinIdenticalVertices only merges vertices whose every attribute matches, so a
// texture seam (one position, two uvs) or a file split into several meshes still leaves
// copies of a position. A cloth torn along its seams is never what the author meant, so
// vertices are welded again here by position alone, across all meshes of the file.
//
// Particles are numbered as the file numbers its vertices (OBJ `v` lines, PLY and STL vertex
// order, glTF accessor order), so that a scene's `pins: {vertices: [0, 1]}` and an exported
// point cache mean the file's vertices 0 and 1: a point cache applies to the original mesh in
// Blender, Maya or Houdini. Where several vertices share a position, the first in the file
// numbers the particle and gives it its uv and colour; the corners on the other side of a
// texture seam keep their own uv (TriangleArrays::cornerUV) for drawing and export.

#include <weft/ClothBuilder.h>

#include "GlbLayout.h"
#include "GltfReferences.h"
#include "MeshFiles.h"
#include "ObjFileVertices.h"
#include "PlyReader.h"
#include "StlReader.h"

#include <assimp/BaseImporter.h>
#include <assimp/Importer.hpp>
#include <assimp/importerdesc.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <deque>
#include <limits>
#include <optional>
#include <sstream>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace weft {

namespace {

using PositionKey = std::array<std::uint32_t, 3>;

struct PositionKeyHash {
    std::size_t operator()(const PositionKey& k) const {
        std::uint64_t h = 1469598103934665603ull;
        for (std::uint32_t w : k) h = (h ^ w) * 1099511628211ull;
        return std::size_t(h);
    }
};

// Bit pattern of a position; -0 and +0 compare equal as floats, so both map to +0.
PositionKey keyOf(const Vec3& p) {
    PositionKey key{};
    for (int a = 0; a < 3; ++a) {
        const float value = p[a] == 0.0f ? 0.0f : p[a];
        std::memcpy(&key[a], &value, sizeof value);
    }
    return key;
}

// Where each vertex of each mesh of the imported scene stands in the file's own numbering:
// what orders the particles. Equal ranks (one mesh placed by two nodes) keep the order in
// which the node tree is walked.
using VertexRanks = std::vector<std::vector<std::uint64_t>>;

// Assimp keeps a glTF's or STL's vertices in file order, mesh after mesh: the rank is the
// running count.
VertexRanks ranksInMeshOrder(const aiScene& scene) {
    VertexRanks ranks(scene.mNumMeshes);
    std::uint64_t next = 0;
    for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
        ranks[m].resize(scene.mMeshes[m]->mNumVertices);
        for (std::uint64_t& rank : ranks[m]) rank = next++;
    }
    return ranks;
}

// An OBJ's vertices reach assimp's meshes one per face corner; each takes the number of the
// first `v` line at its position. Empty when a position matches no `v` line (a file that
// assimp reads otherwise than objFileVertices): the caller falls back on the meshes' order.
std::optional<VertexRanks> ranksInObjOrder(const aiScene& scene, const std::vector<Vec3>& lines) {
    std::unordered_map<PositionKey, std::uint64_t, PositionKeyHash> lineOf;
    lineOf.reserve(lines.size());
    for (std::size_t k = 0; k < lines.size(); ++k) lineOf.emplace(keyOf(lines[k]), k);
    VertexRanks ranks(scene.mNumMeshes);
    for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
        const aiMesh& mesh = *scene.mMeshes[m];
        ranks[m].resize(mesh.mNumVertices);
        for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
            const aiVector3D& q = mesh.mVertices[v];
            const auto found = lineOf.find(keyOf(Vec3(q.x, q.y, q.z)));
            if (found == lineOf.end()) return std::nullopt;
            ranks[m][v] = found->second;
        }
    }
    return ranks;
}

// Gathers the triangles of every placed mesh, then numbers the particles: one per distinct
// position, in the order of the file's first vertex there.
class Welder {
public:
    Welder(const std::filesystem::path& file, RepeatedTriangles repeats)
        : file_(file), repeats_(repeats) {}

    // Where the vertices of assimp's meshes stand in the file, before addMesh.
    void rankBy(VertexRanks ranks) { ranks_ = std::move(ranks); }

    // `groups`: the named nodes above this placement of the mesh.
    void addMesh(const aiScene& scene, unsigned meshIndex, const aiMatrix4x4& transform,
                 const std::vector<std::size_t>& groups) {
        const aiMesh& mesh = *scene.mMeshes[meshIndex];
        const aiVector3D* uvs = mesh.HasTextureCoords(0) ? mesh.mTextureCoords[0] : nullptr;
        const aiColor4D* colors = mesh.HasVertexColors(0) ? mesh.mColors[0] : nullptr;
        if (colors) hasColors_ = true;
        for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
            const aiFace& face = mesh.mFaces[f];
            // Points and lines left by Triangulate are not cloth.
            if (face.mNumIndices != 3) continue;
            std::array<Corner, 3> c;
            ++faces;
            for (int k = 0; k < 3; ++k) {
                const unsigned vi = face.mIndices[k];
                if (vi >= mesh.mNumVertices)
                    throw BuildError("cloth.mesh", "mesh file '" + file_.string() +
                                                       "': a face of mesh '" + mesh.mName.C_Str() +
                                                       "' uses vertex " + std::to_string(vi) +
                                                       " of " + std::to_string(mesh.mNumVertices));
                const aiVector3D q = transform * mesh.mVertices[vi];
                c[k].position = Vec3(q.x, q.y, q.z);
                if (!c[k].position.allFinite())
                    throw BuildError("cloth.mesh", "mesh file '" + file_.string() + "': vertex " +
                                                       std::to_string(vi) + " of mesh '" +
                                                       mesh.mName.C_Str() + "' is not finite");
                c[k].uv = uvs ? Vec2(uvs[vi].x, uvs[vi].y) : Vec2::Zero();
                c[k].color = colors ? Vec3(colors[vi].r, colors[vi].g, colors[vi].b) : Vec3::Ones();
                c[k].rank = ranks_[meshIndex][vi];
                const aiVector3D& file = mesh.mVertices[vi];
                c[k].filePosition = Vec3(file.x, file.y, file.z);
            }
            addTriangle(c, groups);
        }
    }

    // A PLY file's one mesh, read by PlyReader: its vertices ranked in file order, placed by no
    // transform, in no group.
    void addPly(const PlyMesh& mesh, const std::vector<std::size_t>& noGroups) {
        if (!mesh.colors.empty()) hasColors_ = true;
        for (const auto& face : mesh.triangles) {
            std::array<Corner, 3> c;
            ++faces;
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t vi = face[k];
                c[k].position = c[k].filePosition = mesh.positions[vi];
                c[k].uv = mesh.uvs.empty() ? Vec2::Zero() : mesh.uvs[vi];
                c[k].color = mesh.colors.empty() ? Vec3::Ones() : mesh.colors[vi];
                c[k].rank = vi;
            }
            addTriangle(c, noGroups);
        }
    }

    // An STL file's facets, read by StlReader: three corners each, ranked in file order,
    // placed by no transform, each in the group of its solid's name.
    void addStl(const StlMesh& mesh,
                const std::vector<const std::vector<std::size_t>*>& solidGroups) {
        for (std::size_t f = 0; f < mesh.solidOfFacet.size(); ++f) {
            std::array<Corner, 3> c;
            ++faces;
            for (int k = 0; k < 3; ++k) {
                const std::size_t vi = 3 * f + std::size_t(k);
                c[k].position = c[k].filePosition = mesh.corners[vi];
                c[k].uv = Vec2::Zero();
                c[k].color = Vec3::Ones();
                c[k].rank = vi;
            }
            addTriangle(c, *solidGroups[mesh.solidOfFacet[f]]);
        }
    }

    // Fills the cloth: particles in file order, then the triangles in the order met.
    void finish(Cloth& cloth, std::size_t groupCount, std::vector<std::string> groupNames) {
        std::vector<std::size_t> order(sites_.size());
        for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
        std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
            return sites_[a].rank < sites_[b].rank;
        });
        if (sites_.size() >= std::size_t(std::numeric_limits<Index>::max()))
            throw BuildError("cloth.mesh",
                             "mesh file '" + file_.string() + "' has too many vertices");
        std::vector<Index> particleOf(sites_.size());
        for (std::size_t k = 0; k < order.size(); ++k) {
            const Site& site = sites_[order[k]];
            particleOf[order[k]] = cloth.addParticle(site.position, Real(1), site.uv);
            if (hasColors_) cloth.color.push_back(site.color);
        }
        std::vector<std::vector<Index>> members(groupCount);
        bool seam = false;
        for (const Triangle& triangle : triangles_) {
            std::array<Index, 3> corner;
            for (int k = 0; k < 3; ++k) corner[k] = particleOf[triangle.site[k]];
            // The same three corners again (either orientation) would double a cloth's mass;
            // a solid keeps them wound the other way round (the face two parts share).
            std::array<Index, 3> key = corner;
            if (repeats_ == RepeatedTriangles::Drop) {
                std::sort(key.begin(), key.end());
            } else {
                // The same cycle, from its smallest corner: only the winding tells them apart.
                std::rotate(key.begin(), std::min_element(key.begin(), key.end()), key.end());
            }
            if (!seen_.insert(key).second) {
                if (repeated++ == 0)
                    for (int k = 0; k < 3; ++k) firstRepeated[k] = cloth.x[corner[k]];
                continue;
            }
            cloth.triangles.add(corner[0], corner[1], corner[2], triangle.uv);
            for (int k = 0; k < 3; ++k) seam = seam || triangle.uv[k] != cloth.uv[corner[k]];
            for (std::size_t g : *triangle.groups)
                members[g].insert(members[g].end(), corner.begin(), corner.end());
        }
        // Without a seam every corner's uv is its particle's: nothing to keep per corner.
        if (!seam) cloth.triangles.cornerUV.clear();
        for (std::size_t g = 0; g < groupCount; ++g) {
            std::vector<Index>& vertices = members[g];
            std::sort(vertices.begin(), vertices.end());
            vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
            if (!vertices.empty())
                cloth.groups.push_back({std::move(groupNames[g]), std::move(vertices)});
        }
    }

    // The file's vertices that no particle shows: neither used by a kept triangle nor at the
    // position of one that is (a vertex of dropped triangles only, or of none). `first` is
    // the smallest rank among them that comes before a particle's: from there on, particle
    // numbers are smaller than the file's.
    struct Skipped {
        std::size_t count = 0;
        std::optional<std::uint64_t> first;
    };
    // `fileVertices`: the rank and position of every vertex of the file.
    Skipped skippedVertices(const std::vector<std::pair<std::uint64_t, Vec3>>& fileVertices) const {
        std::uint64_t last = 0;
        for (const Site& site : sites_) last = std::max(last, site.rank);
        Skipped skipped;
        for (const auto& [rank, position] : fileVertices) {
            if (usedRanks_.count(rank) || usedFileKeys_.count(keyOf(position))) continue;
            ++skipped.count;
            if (rank < last && (!skipped.first || rank < *skipped.first)) skipped.first = rank;
        }
        return skipped;
    }

    // Counts, for the notes.
    std::size_t faces = 0;     // triangles met in the file
    std::size_t flat = 0;      // dropped: no area
    std::size_t repeated = 0;  // dropped: the corners of an earlier triangle
    std::array<Vec3, 3> firstFlat{}, firstRepeated{};

private:
    struct Corner {
        Vec3 position;      // where the file places it
        Vec3 filePosition;  // as the file writes it, before any node's transform
        Vec2 uv;
        Vec3 color;
        std::uint64_t rank = 0;
    };
    // A distinct position: the particle-to-be, with the attributes of its first file vertex.
    struct Site {
        Vec3 position;
        Vec2 uv;
        Vec3 color;
        std::uint64_t rank = 0;
    };
    struct Triangle {
        std::array<std::size_t, 3> site{};
        std::array<Vec2, 3> uv;
        const std::vector<std::size_t>* groups = nullptr;
    };

    void addTriangle(const std::array<Corner, 3>& c, const std::vector<std::size_t>& groups) {
        // A triangle without area (a repeated corner, or three corners in a line) has no
        // normal and no mass to lump; dropped before its corners become particles.
        const std::array<Vec3, 3> p{c[0].position, c[1].position, c[2].position};
        if (isFlat(p)) {
            if (flat++ == 0) firstFlat = p;
            return;
        }
        Triangle triangle;
        for (int k = 0; k < 3; ++k) {
            triangle.site[k] = siteFor(c[k]);
            triangle.uv[k] = c[k].uv;
            usedRanks_.insert(c[k].rank);
            usedFileKeys_.insert(keyOf(c[k].filePosition));
        }
        triangle.groups = &groups;
        triangles_.push_back(triangle);
    }

    // Twice the area against the longest edge squared: the height over the base. Below
    // float's resolution the triangle is a line or a point.
    static bool isFlat(const std::array<Vec3, 3>& p) {
        const Vec3d a = p[0].cast<double>(), b = p[1].cast<double>(), c = p[2].cast<double>();
        const double longest =
            std::max({(b - a).squaredNorm(), (c - a).squaredNorm(), (c - b).squaredNorm()});
        return !(longest > 0) || (b - a).cross(c - a).norm() <= 1e-6 * longest;
    }

    struct TriangleHash {
        std::size_t operator()(const std::array<Index, 3>& t) const {
            std::uint64_t h = 1469598103934665603ull;
            for (Index i : t) h = (h ^ std::uint32_t(i)) * 1099511628211ull;
            return std::size_t(h);
        }
    };

    std::size_t siteFor(const Corner& corner) {
        const PositionKey key = keyOf(corner.position);
        const auto found = index_.find(key);
        if (found == index_.end()) {
            index_.emplace(key, sites_.size());
            sites_.push_back({corner.position, corner.uv, corner.color, corner.rank});
            return sites_.size() - 1;
        }
        // The file's earlier vertex at this position gives the particle its uv and colour.
        Site& site = sites_[found->second];
        if (corner.rank < site.rank) site = {site.position, corner.uv, corner.color, corner.rank};
        return found->second;
    }

    const std::filesystem::path& file_;
    RepeatedTriangles repeats_;
    VertexRanks ranks_;
    bool hasColors_ = false;
    std::vector<Site> sites_;
    std::vector<Triangle> triangles_;
    std::unordered_map<PositionKey, std::size_t, PositionKeyHash> index_;
    std::unordered_set<std::array<Index, 3>, TriangleHash> seen_;
    std::unordered_set<std::uint64_t> usedRanks_;
    std::unordered_set<PositionKey, PositionKeyHash> usedFileKeys_;
};

std::string cornersText(const std::array<Vec3, 3>& p) {
    std::ostringstream out;
    for (int k = 0; k < 3; ++k)
        out << (k ? ", " : "") << "(" << p[k].x() << ", " << p[k].y() << ", " << p[k].z() << ")";
    return out.str();
}

std::string plural(std::size_t n, const char* word) {
    return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

// Edges used by more than two triangles: a cloth can still be simulated (each edge keeps its
// structural spring), but no shear or bend spring is made across them (MeshSprings.cpp).
std::size_t nonManifoldEdges(const Cloth& cloth) {
    std::unordered_map<std::uint64_t, int> uses;
    uses.reserve(cloth.triangles.size() * 3);
    for (const auto& t : cloth.triangles.v)
        for (int k = 0; k < 3; ++k) {
            Index a = t[k], b = t[(k + 1) % 3];
            if (a > b) std::swap(a, b);
            ++uses[(std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b)];
        }
    std::size_t count = 0;
    for (const auto& [edge, n] : uses)
        if (n > 2) ++count;
    return count;
}

// What the importer gave, before any post-processing step relies on it: every mesh and
// face present, every face index naming a vertex of its mesh, every vertex finite (assimp's
// steps sort and compare positions: a NaN fails an assertion that aborts the program).
void checkImportedMeshes(const aiScene& scene, const std::string& name) {
    if (scene.mNumMeshes > 0 && !scene.mMeshes)
        throw BuildError("cloth.mesh", "mesh file '" + name + "': assimp returned no mesh array");
    for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
        const aiMesh* mesh = scene.mMeshes[m];
        if (!mesh || (mesh->mNumFaces > 0 && !mesh->mFaces) ||
            (mesh->mNumVertices > 0 && !mesh->mVertices))
            throw BuildError("cloth.mesh", "mesh file '" + name + "': mesh " + std::to_string(m) +
                                               " lacks its faces or vertices");
        for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
            const aiVector3D& q = mesh->mVertices[v];
            if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z))
                throw BuildError("cloth.mesh",
                                 "mesh file '" + name + "': vertex " + std::to_string(v) +
                                     " of mesh '" + mesh->mName.C_Str() + "' is not finite (" +
                                     std::to_string(q.x) + ", " + std::to_string(q.y) + ", " +
                                     std::to_string(q.z) + ")");
        }
        for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
            const aiFace& face = mesh->mFaces[f];
            if (face.mNumIndices > 0 && !face.mIndices)
                throw BuildError("cloth.mesh", "mesh file '" + name + "': face " +
                                                   std::to_string(f) + " of mesh '" +
                                                   mesh->mName.C_Str() + "' has no indices");
            for (unsigned k = 0; k < face.mNumIndices; ++k)
                if (face.mIndices[k] >= mesh->mNumVertices)
                    throw BuildError("cloth.mesh",
                                     "mesh file '" + name + "': face " + std::to_string(f) +
                                         " of mesh '" + mesh->mName.C_Str() + "' uses vertex " +
                                         std::to_string(face.mIndices[k]) + "; the mesh has " +
                                         std::to_string(mesh->mNumVertices));
        }
    }
}

// The named nodes of the file as groups of vertices: an OBJ's `g` groups and `o` objects
// (assimp makes a node of each), a glTF's or FBX's nodes. A mesh belongs to every named node
// above it; nodes of one name make one group.
class NodeGroups {
public:
    // The groups of a part named `name` (none when empty) under `parent`.
    const std::vector<std::size_t>& under(const std::vector<std::size_t>& parent,
                                          const std::string& name) {
        std::vector<std::size_t> groups = parent;
        if (!name.empty()) {
            const auto found = ids_.try_emplace(name, names_.size());
            if (found.second) names_.push_back(name);
            if (std::find(groups.begin(), groups.end(), found.first->second) == groups.end())
                groups.push_back(found.first->second);
        }
        lists_.push_back(std::move(groups));
        return lists_.back();
    }
    const std::vector<std::size_t>& none() {
        if (lists_.empty()) lists_.emplace_back();
        return lists_.front();
    }
    const std::vector<std::string>& names() const { return names_; }

private:
    std::vector<std::string> names_;
    std::unordered_map<std::string, std::size_t> ids_;
    std::deque<std::vector<std::size_t>> lists_;  // stable: triangles point at them
};

// Walks the node tree so that meshes placed by a node transform (glTF, FBX, Collada) land
// where the file puts them.
void addNode(Welder& welder, NodeGroups& groups, const std::vector<std::size_t>& parentGroups,
             const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent,
             std::vector<bool>& used, bool root) {
    const aiMatrix4x4 transform = parent * node.mTransformation;
    // The root node, named after the file, is no group.
    const std::vector<std::size_t>& nodeGroups =
        groups.under(parentGroups, root ? std::string() : std::string(node.mName.C_Str()));
    for (unsigned m = 0; m < node.mNumMeshes; ++m) {
        const unsigned mesh = node.mMeshes[m];
        if (mesh >= scene.mNumMeshes) continue;
        welder.addMesh(scene, mesh, transform, nodeGroups);
        used[mesh] = true;
    }
    for (unsigned c = 0; c < node.mNumChildren; ++c)
        addNode(welder, groups, nodeGroups, scene, *node.mChildren[c], transform, used, false);
}

bool hasObjExtension(const std::filesystem::path& file) { return hasExtension(file, ".obj"); }

// Every vertex of the file with its rank, for the notes on vertices that are no particles.
struct FileVertices {
    std::vector<std::pair<std::uint64_t, Vec3>> all;
    bool objOrderLost = false;  // an OBJ whose `v` lines assimp's positions do not match
};

// A PLY file, through Weft's own reader: assimp trusts a PLY header, and one that does not
// match its data made it hang, crash or ask for gigabytes.
FileVertices weldPly(const std::filesystem::path& file, Welder& welder, NodeGroups& groups) {
    const PlyMesh mesh = readPly(file);
    welder.addPly(mesh, groups.none());
    FileVertices vertices;
    vertices.all.reserve(mesh.positions.size());
    for (std::size_t k = 0; k < mesh.positions.size(); ++k)
        vertices.all.emplace_back(k, mesh.positions[k]);
    return vertices;
}

// An STL file, through Weft's own reader: assimp's keeps what it had built of a bad file.
FileVertices weldStl(const std::filesystem::path& file, Welder& welder, NodeGroups& groups) {
    const StlMesh mesh = readStl(file);
    std::vector<const std::vector<std::size_t>*> solidGroups;
    for (const std::string& solid : mesh.solids)
        solidGroups.push_back(&groups.under(groups.none(), solid));
    welder.addStl(mesh, solidGroups);
    FileVertices vertices;
    vertices.all.reserve(mesh.corners.size());
    for (std::size_t k = 0; k < mesh.corners.size(); ++k)
        vertices.all.emplace_back(k, mesh.corners[k]);
    return vertices;
}

// Whether an importer's list of extensions ("gltf glb") holds `extension` ("gltf").
bool declaresExtension(const char* extensions, const std::string& extension) {
    std::istringstream words(extensions ? extensions : "");
    std::string word;
    while (words >> word)
        if (word == extension) return true;
    return false;
}

// Leaves the importer with the readers that declare the file's extension, when any does.
// Assimp otherwise offers a file that its own readers refuse to every other reader that
// finds one of its words in it: the OpenGEX reader took a 13-byte .gltf file for its own
// and read past its end. A file whose extension no reader declares is left to assimp's
// guess.
void keepOnlyReadersOf(Assimp::Importer& importer, const std::filesystem::path& file) {
    std::string extension = lowerCaseExtension(file);
    if (!extension.empty()) extension.erase(0, 1);  // the dot
    std::vector<Assimp::BaseImporter*> others;
    bool declared = false;
    for (std::size_t k = 0; k < importer.GetImporterCount(); ++k) {
        const aiImporterDesc* description = importer.GetImporterInfo(k);
        if (description && declaresExtension(description->mFileExtensions, extension))
            declared = true;
        else
            others.push_back(importer.GetImporter(k));
    }
    if (!declared) return;
    // An unregistered reader is the caller's again.
    for (Assimp::BaseImporter* other : others)
        if (importer.UnregisterLoader(other) == AI_SUCCESS) delete other;
}

FileVertices weldWithAssimp(const std::filesystem::path& file, Welder& welder, NodeGroups& groups) {
    const std::string name = file.string();
    // Read first, checked, then post-processed: assimp's steps index vertices by the faces'
    // numbers without a check, and a face that names a vertex the file lacks crashes them.
    Assimp::Importer importer;
    keepOnlyReadersOf(importer, file);
    const aiScene* scene = importer.ReadFile(name, 0);
    if (scene) checkImportedMeshes(*scene, name);
    // No step that joins or sorts vertices: their order in the meshes is the file's (STL,
    // glTF), or what recovers it (OBJ).
    if (scene) scene = importer.ApplyPostProcessing(aiProcess_Triangulate);
    if (!scene)
        throw BuildError("cloth.mesh",
                         "cannot read mesh file '" + name + "': " + importer.GetErrorString());
    if (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE)
        throw BuildError("cloth.mesh",
                         "mesh file '" + name + "' is incomplete (assimp could not read it all)");

    // An OBJ's `v` lines (assimp drops those that no face uses), or the meshes' vertices.
    FileVertices vertices;
    std::optional<VertexRanks> ranks;
    if (hasObjExtension(file)) {
        const std::vector<Vec3> lines = objFileVertices(file);
        ranks = ranksInObjOrder(*scene, lines);
        if (ranks)
            for (std::size_t k = 0; k < lines.size(); ++k) vertices.all.emplace_back(k, lines[k]);
    }
    vertices.objOrderLost = hasObjExtension(file) && !ranks;
    if (!ranks) {
        ranks = ranksInMeshOrder(*scene);
        for (unsigned m = 0; m < scene->mNumMeshes; ++m)
            for (unsigned v = 0; v < scene->mMeshes[m]->mNumVertices; ++v) {
                const aiVector3D& q = scene->mMeshes[m]->mVertices[v];
                vertices.all.emplace_back((*ranks)[m][v], Vec3(q.x, q.y, q.z));
            }
    }

    welder.rankBy(std::move(*ranks));
    std::vector<bool> used(scene->mNumMeshes, false);
    if (scene->mRootNode)
        addNode(welder, groups, groups.none(), *scene, *scene->mRootNode, aiMatrix4x4(), used,
                true);
    // A mesh that no node places still belongs to the file.
    for (unsigned m = 0; m < scene->mNumMeshes; ++m)
        if (!used[m]) welder.addMesh(*scene, m, aiMatrix4x4(), groups.none());
    return vertices;
}

}  // namespace

Cloth loadMeshGeometry(const std::filesystem::path& file) {
    return loadMeshGeometry(file, nullptr);
}

Cloth loadMeshGeometry(const std::filesystem::path& file, BuildNotes* notes) {
    return loadMeshGeometry(file, notes, RepeatedTriangles::Drop);
}

Cloth loadMeshGeometry(const std::filesystem::path& file, BuildNotes* notes,
                       RepeatedTriangles repeats) {
    const std::string name = file.string();
    std::error_code error;
    if (!std::filesystem::is_regular_file(file, error))
        throw BuildError("cloth.mesh",
                         "mesh file '" + name + "' does not exist or is not a regular file");
    if (std::filesystem::file_size(file, error) == 0 && !error)
        throw BuildError("cloth.mesh", "mesh file '" + name + "' is empty (0 bytes)");

    // Assimp trusts a GLB's chunk lengths (one longer than the file had it allocate them) and
    // a glTF's indices (one that names nothing crashed it).
    if (looksLikeGlb(file)) checkGlbLayout(file);
    if (looksLikeGltf(file)) checkGltfReferences(file);

    Cloth cloth;
    Welder welder(file, repeats);
    NodeGroups groups;
    const FileVertices vertices = looksLikePly(file)   ? weldPly(file, welder, groups)
                                  : looksLikeStl(file) ? weldStl(file, welder, groups)
                                                       : weldWithAssimp(file, welder, groups);
    welder.finish(cloth, groups.names().size(), groups.names());

    if (welder.faces == 0)
        throw BuildError("cloth.mesh",
                         "mesh file '" + name + "' has no triangles (a cloth needs faces)");
    if (cloth.triangles.empty())
        throw BuildError("cloth.mesh", "mesh file '" + name +
                                           "' has no triangle with an area: its " +
                                           plural(welder.faces, "triangle") +
                                           (welder.faces == 1 ? " is" : " are") +
                                           " degenerate (the first has corners " +
                                           cornersText(welder.firstFlat) + ")");
    if (notes) {
        const std::string prefix = "mesh file '" + name + "': ";
        if (welder.flat > 0)
            notes->push_back(prefix + "dropped " + plural(welder.flat, "triangle") + " of " +
                             std::to_string(welder.faces) +
                             " with no area (two corners at one place or all three in a line; "
                             "the first has corners " +
                             cornersText(welder.firstFlat) + ")");
        if (welder.repeated > 0)
            notes->push_back(prefix + "dropped " + plural(welder.repeated, "triangle") +
                             " that repeat the corners of an earlier one" +
                             std::string(repeats == RepeatedTriangles::Drop
                                             ? ""
                                             : ", wound the same way round") +
                             " (the first has corners " + cornersText(welder.firstRepeated) + ")");
        const auto skipped = welder.skippedVertices(vertices.all);
        if (skipped.first)
            notes->push_back(prefix +
                             (skipped.count == 1 ? std::string("1 vertex of the file belongs")
                                                 : std::to_string(skipped.count) +
                                                       " vertices of the file belong") +
                             " to no triangle with an area and are no particles: from the "
                             "file's vertex " +
                             std::to_string(*skipped.first) +
                             " on, particles are numbered without them");
        if (vertices.objOrderLost)
            notes->push_back(prefix + "the positions assimp read do not match the file's `v` "
                                      "lines: particles are numbered in the order of the face "
                                      "corners, not of the file's vertices");
        if (const std::size_t edges = nonManifoldEdges(cloth))
            notes->push_back(prefix + plural(edges, "edge") +
                             " shared by more than two triangles (non-manifold): each keeps its "
                             "structural spring, and no shear or bend spring crosses it");
    }
    return cloth;
}

}  // namespace weft
