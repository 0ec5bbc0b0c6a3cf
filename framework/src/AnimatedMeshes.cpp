#include "AnimatedMeshes.h"

namespace weft {

bool MeshAnimation::animated() const {
    for (std::size_t f = 1; f < positions.size(); ++f)
        if (positions[f] != positions.front()) return true;
    return false;
}

void AnimatedMeshes::add(const Cloth& cloth, const std::vector<ColliderSurface>& colliders) {
    if (frames_ == 0) {
        MeshAnimation clothMesh;
        clothMesh.name = "cloth";
        if (seams_ == Seams::Split || cloth.triangles.cornerUV.empty()) {
            surface_ = texturedSurface(cloth);
        } else {
            // The particles as they are, each corner with its own uv.
            surface_ = particleSurface(cloth);
            for (std::size_t t = 0; t < cloth.triangles.size(); ++t)
                for (int k = 0; k < 3; ++k) clothMesh.cornerUV.push_back(cornerUV(cloth, t, k));
        }
        clothMesh.triangles = surface_.triangles;
        clothMesh.uv = surface_.uv;
        meshes_.push_back(std::move(clothMesh));
        if (withColliders_)
            for (const ColliderSurface& collider : colliders) {
                MeshAnimation mesh;
                mesh.name = collider.name;
                mesh.triangles = collider.mesh.triangles;
                meshes_.push_back(std::move(mesh));
            }
    }
    const std::vector<Vec3> particleNormals = vertexNormals(cloth);
    MeshAnimation& clothMesh = meshes_.front();
    std::vector<Vec3> positions(surface_.vertexCount()), normals(surface_.vertexCount());
    for (std::size_t k = 0; k < surface_.vertexCount(); ++k) {
        const auto p = std::size_t(surface_.particle[k]);
        positions[k] = cloth.x[p];
        normals[k] = particleNormals[p];
    }
    clothMesh.positions.push_back(std::move(positions));
    clothMesh.normals.push_back(std::move(normals));

    for (std::size_t c = 1; c < meshes_.size(); ++c) {
        MeshAnimation& mesh = meshes_[c];
        const RenderMesh* now = nullptr;
        for (const ColliderSurface& collider : colliders)
            if (collider.name == mesh.name) now = &collider.mesh;
        const bool fits = now && (mesh.positions.empty() ||
                                  now->positions.size() == mesh.positions.front().size());
        if (fits) {
            mesh.positions.push_back(now->positions);
            mesh.normals.push_back(now->normals);
        } else if (!mesh.positions.empty()) {
            mesh.positions.push_back(mesh.positions.back());
            mesh.normals.push_back(mesh.normals.back());
        }
    }
    ++frames_;
}

}  // namespace weft
