// Mesh loading through assimp: any format it reads (OBJ, PLY, STL, glTF, ...) becomes one
// welded cloth.
//
// Assimp's JoinIdenticalVertices only merges vertices whose every attribute matches, so a
// texture seam (one position, two uvs) or a file split into several meshes still leaves
// copies of a position. A cloth torn along its seams is never what the author meant, so
// vertices are welded again here by position alone, across all meshes of the file; the
// first uv seen for a position wins. Particles are numbered in the order triangles first
// use them (for OBJ: the order of the face corners), which is deterministic for a file.

#include <weft/ClothBuilder.h>

#include "PlyLayout.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <sstream>
#include <unordered_map>
#include <unordered_set>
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

class Welder {
public:
    Welder(Cloth& cloth, const std::filesystem::path& file, RepeatedTriangles repeats)
        : cloth_(cloth), file_(file), repeats_(repeats) {}

    void addMesh(const aiMesh& mesh, const aiMatrix4x4& transform) {
        const aiVector3D* uvs = mesh.HasTextureCoords(0) ? mesh.mTextureCoords[0] : nullptr;
        for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
            const aiFace& face = mesh.mFaces[f];
            // Points and lines left by Triangulate are not cloth.
            if (face.mNumIndices != 3) continue;
            std::array<Vec3, 3> p;
            std::array<Vec2, 3> t;
            ++faces;
            for (int k = 0; k < 3; ++k) {
                const unsigned vi = face.mIndices[k];
                if (vi >= mesh.mNumVertices)
                    throw BuildError("cloth.mesh", "mesh file '" + file_.string() +
                                                       "': a face of mesh '" + mesh.mName.C_Str() +
                                                       "' uses vertex " + std::to_string(vi) +
                                                       " of " + std::to_string(mesh.mNumVertices));
                const aiVector3D q = transform * mesh.mVertices[vi];
                p[k] = Vec3(q.x, q.y, q.z);
                if (!p[k].allFinite())
                    throw BuildError("cloth.mesh", "mesh file '" + file_.string() + "': vertex " +
                                                       std::to_string(vi) + " of mesh '" +
                                                       mesh.mName.C_Str() + "' is not finite");
                t[k] = uvs ? Vec2(uvs[vi].x, uvs[vi].y) : Vec2::Zero();
            }
            // A triangle without area (a repeated corner, or three corners in a line) has no
            // normal and no mass to lump; dropped before its corners become particles.
            if (isFlat(p)) {
                if (flat++ == 0) firstFlat = p;
                continue;
            }
            const std::array<PositionKey, 3> keys{keyOf(p[0]), keyOf(p[1]), keyOf(p[2])};
            std::array<Index, 3> corner;
            for (int k = 0; k < 3; ++k) corner[k] = particleFor(keys[k], p[k], t[k]);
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
                if (repeated++ == 0) firstRepeated = p;
                continue;
            }
            cloth_.triangles.add(corner[0], corner[1], corner[2]);
        }
    }

    // Counts, for the notes.
    std::size_t faces = 0;     // triangles met in the file
    std::size_t flat = 0;      // dropped: no area
    std::size_t repeated = 0;  // dropped: the corners of an earlier triangle
    std::array<Vec3, 3> firstFlat{}, firstRepeated{};

private:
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

    Index particleFor(const PositionKey& key, const Vec3& p, const Vec2& t) {
        const auto found = index_.find(key);
        if (found != index_.end()) return found->second;
        if (cloth_.x.size() >= std::size_t(std::numeric_limits<Index>::max()))
            throw BuildError("cloth.mesh",
                             "mesh file '" + file_.string() + "' has too many vertices");
        const Index created = cloth_.addParticle(p, Real(1), t);
        index_.emplace(key, created);
        return created;
    }

    Cloth& cloth_;
    const std::filesystem::path& file_;
    RepeatedTriangles repeats_;
    std::unordered_map<PositionKey, Index, PositionKeyHash> index_;
    std::unordered_set<std::array<Index, 3>, TriangleHash> seen_;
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

// Walks the node tree so that meshes placed by a node transform (glTF, FBX, Collada) land
// where the file puts them.
void addNode(Welder& welder, const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent,
             std::vector<bool>& used) {
    const aiMatrix4x4 transform = parent * node.mTransformation;
    for (unsigned m = 0; m < node.mNumMeshes; ++m) {
        const unsigned mesh = node.mMeshes[m];
        if (mesh >= scene.mNumMeshes) continue;
        welder.addMesh(*scene.mMeshes[mesh], transform);
        used[mesh] = true;
    }
    for (unsigned c = 0; c < node.mNumChildren; ++c)
        addNode(welder, scene, *node.mChildren[c], transform, used);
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

    // Assimp trusts a PLY header; one that does not match its data hangs or crashes it.
    if (looksLikePly(file)) checkPlyLayout(file);

    // Read first, checked, then post-processed: assimp's steps index vertices by the faces'
    // numbers without a check, and a face that names a vertex the file lacks crashes them.
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(name, 0);
    if (scene) checkImportedMeshes(*scene, name);
    if (scene)
        scene =
            importer.ApplyPostProcessing(aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
    if (!scene)
        throw BuildError("cloth.mesh",
                         "cannot read mesh file '" + name + "': " + importer.GetErrorString());
    if (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE)
        throw BuildError("cloth.mesh",
                         "mesh file '" + name + "' is incomplete (assimp could not read it all)");

    Cloth cloth;
    Welder welder(cloth, file, repeats);
    std::vector<bool> used(scene->mNumMeshes, false);
    if (scene->mRootNode) addNode(welder, *scene, *scene->mRootNode, aiMatrix4x4(), used);
    // A mesh that no node places still belongs to the file.
    for (unsigned m = 0; m < scene->mNumMeshes; ++m)
        if (!used[m]) welder.addMesh(*scene->mMeshes[m], aiMatrix4x4());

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
        if (const std::size_t edges = nonManifoldEdges(cloth))
            notes->push_back(prefix + plural(edges, "edge") +
                             " shared by more than two triangles (non-manifold): each keeps its "
                             "structural spring, and no shear or bend spring crosses it");
    }
    return cloth;
}

}  // namespace weft
