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

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <unordered_map>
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
    Welder(Cloth& cloth, const std::filesystem::path& file) : cloth_(cloth), file_(file) {}

    void addMesh(const aiMesh& mesh, const aiMatrix4x4& transform) {
        const aiVector3D* uvs = mesh.HasTextureCoords(0) ? mesh.mTextureCoords[0] : nullptr;
        for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
            const aiFace& face = mesh.mFaces[f];
            // Points and lines left by Triangulate are not cloth.
            if (face.mNumIndices != 3) continue;
            std::array<Vec3, 3> p;
            std::array<Vec2, 3> t;
            for (int k = 0; k < 3; ++k) {
                const unsigned vi = face.mIndices[k];
                const aiVector3D q = transform * mesh.mVertices[vi];
                p[k] = Vec3(q.x, q.y, q.z);
                if (!p[k].allFinite())
                    throw BuildError("mesh file '" + file_.string() + "': vertex " +
                                     std::to_string(vi) + " of mesh '" + mesh.mName.C_Str() +
                                     "' is not finite");
                t[k] = uvs ? Vec2(uvs[vi].x, uvs[vi].y) : Vec2::Zero();
            }
            const std::array<PositionKey, 3> keys{keyOf(p[0]), keyOf(p[1]), keyOf(p[2])};
            // A triangle with a repeated corner has no area and no edges worth a spring.
            if (keys[0] == keys[1] || keys[1] == keys[2] || keys[0] == keys[2]) continue;
            std::array<Index, 3> corner;
            for (int k = 0; k < 3; ++k) corner[k] = particleFor(keys[k], p[k], t[k]);
            cloth_.triangles.add(corner[0], corner[1], corner[2]);
        }
    }

private:
    Index particleFor(const PositionKey& key, const Vec3& p, const Vec2& t) {
        const auto found = index_.find(key);
        if (found != index_.end()) return found->second;
        if (cloth_.x.size() >= std::size_t(std::numeric_limits<Index>::max()))
            throw BuildError("mesh file '" + file_.string() + "' has too many vertices");
        const Index created = cloth_.addParticle(p, Real(1), t);
        index_.emplace(key, created);
        return created;
    }

    Cloth& cloth_;
    const std::filesystem::path& file_;
    std::unordered_map<PositionKey, Index, PositionKeyHash> index_;
};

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
    const std::string name = file.string();
    std::error_code error;
    if (!std::filesystem::is_regular_file(file, error))
        throw BuildError("mesh file '" + name + "' does not exist or is not a regular file");

    Assimp::Importer importer;
    const aiScene* scene =
        importer.ReadFile(name, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
    if (!scene)
        throw BuildError("cannot read mesh file '" + name + "': " + importer.GetErrorString());
    if (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE)
        throw BuildError("mesh file '" + name + "' is incomplete (assimp could not read it all)");

    Cloth cloth;
    Welder welder(cloth, file);
    std::vector<bool> used(scene->mNumMeshes, false);
    if (scene->mRootNode) addNode(welder, *scene, *scene->mRootNode, aiMatrix4x4(), used);
    // A mesh that no node places still belongs to the file.
    for (unsigned m = 0; m < scene->mNumMeshes; ++m)
        if (!used[m]) welder.addMesh(*scene->mMeshes[m], aiMatrix4x4());

    if (cloth.triangles.empty())
        throw BuildError("mesh file '" + name + "' has no triangles (a cloth needs faces)");
    return cloth;
}

}  // namespace weft
