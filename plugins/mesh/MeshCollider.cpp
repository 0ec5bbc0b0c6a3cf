#include "MeshCollider.h"

#include <weft/ClothBuilder.h>

#include <cmath>
#include <map>
#include <numbers>
#include <utility>

namespace weft::mesh {

namespace {

// Below this distance from the surface a direction from the nearest point is mostly rounding;
// the surface's own normal is used instead.
constexpr Real kOnSurface = 1e-7f;

Real angleAt(const Vec3& corner, const Vec3& a, const Vec3& b) {
    const Vec3 u = (a - corner).normalized(), v = (b - corner).normalized();
    return std::acos(std::clamp(u.dot(v), Real(-1), Real(1)));
}

}  // namespace

MeshCollider::MeshCollider()
    : SurfaceCollider("stop particles inside a closed mesh and put them on its surface") {
    params()
        .file("file", file_, "")
        .filter("Meshes (*.obj *.ply *.stl *.gltf *.glb *.fbx *.dae *.off)")
        .group("Mesh")
        .help("The triangle mesh, relative to the scene file: any format assimp reads.");
    params()
        .vec3("translate", translate_, Vec3d::Zero())
        .unit("m")
        .group("Mesh")
        .help("Where the mesh's origin is put, after scaling and rotating.");
    params()
        .vec3("rotate", rotate_, Vec3d::Zero())
        .unit("deg")
        .group("Mesh")
        .help("Rotation in degrees about X, then Y, then Z (Blender's XYZ Euler).");
    params()
        .vec3("scale", scale_, Vec3d::Ones())
        .group("Mesh")
        .help("Scale along the file's X, Y and Z, applied first; no factor may be 0.");
}

Eigen::Isometry3d MeshCollider::placement() const {
    constexpr double toRadians = std::numbers::pi / 180;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translate(translate_);
    pose.rotate(Eigen::AngleAxisd(rotate_.z() * toRadians, Vec3d::UnitZ()));
    pose.rotate(Eigen::AngleAxisd(rotate_.y() * toRadians, Vec3d::UnitY()));
    pose.rotate(Eigen::AngleAxisd(rotate_.x() * toRadians, Vec3d::UnitX()));
    return pose;
}

void MeshCollider::checkShape() const {
    if (scale_.x() == 0 || scale_.y() == 0 || scale_.z() == 0)
        throw ParameterError(name(), "scale",
                             "a scale factor of 0 flattens the mesh; expected non-zero factors");
    if (file_.empty())
        throw ParameterError(name(), "file",
                             "no mesh file given; expected a path such as table.obj");
    if (loadedFile_ != file_ || loadedScale_ != scale_) load();
}

void MeshCollider::load() const {
    const std::filesystem::path path = resolvePath(file_);
    Cloth geometry;
    try {
        geometry = loadMeshGeometry(path);
    } catch (const BuildError& error) {
        throw ParameterError(name(), "file", error.what());
    }
    std::vector<Vec3> vertices = geometry.x;
    for (Vec3& v : vertices) v = (v.cast<double>().cwiseProduct(scale_)).cast<Real>();
    std::vector<TriangleBvh::Triangle> triangles = geometry.triangles.v;
    // A mirroring scale turns the winding inside out.
    if (scale_.x() * scale_.y() * scale_.z() < 0)
        for (auto& t : triangles) std::swap(t[1], t[2]);

    // Closed: every edge is used once in each direction.
    std::map<std::pair<Index, Index>, int> uses;
    for (const auto& t : triangles)
        for (int k = 0; k < 3; ++k) ++uses[{t[k], t[(k + 1) % 3]}];
    bool closed = true;
    for (const auto& [edge, count] : uses) {
        const auto back = uses.find({edge.second, edge.first});
        if (count != 1 || back == uses.end() || back->second != 1) {
            closed = false;
            break;
        }
    }
    if (closed) {
        // Wound inside out (a negative volume): the normals must point out of the solid.
        double volume = 0;
        for (const auto& t : triangles)
            volume += vertices[t[0]].cast<double>().dot(
                vertices[t[1]].cast<double>().cross(vertices[t[2]].cast<double>()));
        if (volume < 0)
            for (auto& t : triangles) std::swap(t[1], t[2]);
    }

    std::vector<Vec3> faces(triangles.size());
    std::vector<Vec3> corners(vertices.size(), Vec3::Zero());
    std::map<std::pair<Index, Index>, Vec3> edgeSums;
    for (std::size_t f = 0; f < triangles.size(); ++f) {
        const auto& t = triangles[f];
        const Vec3 &a = vertices[t[0]], &b = vertices[t[1]], &c = vertices[t[2]];
        faces[f] = (b - a).cross(c - a).normalized();
        corners[t[0]] += angleAt(a, b, c) * faces[f];
        corners[t[1]] += angleAt(b, c, a) * faces[f];
        corners[t[2]] += angleAt(c, a, b) * faces[f];
        for (int k = 0; k < 3; ++k) {
            const Index i = t[k], j = t[(k + 1) % 3];
            // Inserted as zero: an Eigen vector left to its default constructor is not.
            edgeSums.try_emplace({std::min(i, j), std::max(i, j)}, Vec3::Zero())
                .first->second += faces[f];
        }
    }
    for (Vec3& n : corners) n.normalize();
    std::vector<std::array<Vec3, 3>> edges(triangles.size());
    for (std::size_t f = 0; f < triangles.size(); ++f)
        for (int k = 0; k < 3; ++k) {
            const Index i = triangles[f][k], j = triangles[f][(k + 1) % 3];
            edges[f][k] = edgeSums[{std::min(i, j), std::max(i, j)}].normalized();
        }

    bvh_ = TriangleBvh(std::move(vertices), std::move(triangles));
    faceNormals_ = std::move(faces);
    cornerNormals_ = std::move(corners);
    edgeNormals_ = std::move(edges);
    closed_ = closed;
    loadedFile_ = file_;
    loadedScale_ = scale_;
}

Vec3 MeshCollider::pseudoNormal(const TriangleBvh::Nearest& at) const {
    switch (at.feature) {
    case TriangleBvh::Feature::Corner:
        return cornerNormals_[bvh_.triangles()[at.triangle][at.index]];
    case TriangleBvh::Feature::Edge: return edgeNormals_[at.triangle][at.index];
    case TriangleBvh::Feature::Face: break;
    }
    return faceNormals_[at.triangle];
}

std::optional<SurfacePoint> MeshCollider::nearest(const Vec3& p, Real within) const {
    std::optional<TriangleBvh::Nearest> at = bvh_.nearest(p, within);
    // A point deep inside a closed solid is inside however far the surface is.
    if (!at && closed_ && bvh_.contains(p))
        at = bvh_.nearest(p, std::numeric_limits<Real>::infinity());
    if (!at) return std::nullopt;
    const Vec3 towards = p - at->point;
    const Vec3 surfaceNormal = pseudoNormal(*at);
    const bool inside = closed_ && towards.dot(surfaceNormal) < 0;
    Vec3 n;
    if (at->distance > kOnSurface)
        n = inside ? Vec3(-towards / at->distance) : Vec3(towards / at->distance);
    else  // on the surface: its own normal, on the particle's side for a sheet
        n = closed_ || towards.dot(surfaceNormal) >= 0 ? surfaceNormal : Vec3(-surfaceNormal);
    return SurfacePoint{at->point, n, inside ? -at->distance : at->distance};
}

std::optional<SurfacePoint> MeshCollider::firstCrossing(const Vec3& from, const Vec3& to) const {
    const std::optional<TriangleBvh::Crossing> hit = bvh_.firstCrossing(from, to);
    if (!hit) return std::nullopt;
    const Vec3 face = faceNormals_[hit->triangle];
    if (closed_) {
        // Leaving a solid is no contact: the path started inside it.
        if ((to - from).dot(face) >= 0) return std::nullopt;
        return SurfacePoint{hit->point, face, 0};
    }
    return SurfacePoint{hit->point, (from - hit->point).dot(face) >= 0 ? face : Vec3(-face), 0};
}

RenderMesh MeshCollider::localRenderMesh() const {
    checkShape();
    RenderMesh mesh;
    const auto& vertices = bvh_.vertices();
    const auto& triangles = bvh_.triangles();
    mesh.positions.reserve(3 * triangles.size());
    mesh.normals.reserve(3 * triangles.size());
    mesh.triangles.reserve(triangles.size());
    // Flat: a corner per face, so that the hard edges of a table stay hard.
    for (std::size_t f = 0; f < triangles.size(); ++f) {
        std::array<std::uint32_t, 3> corners{};
        for (int k = 0; k < 3; ++k)
            corners[k] = mesh.addVertex(vertices[triangles[f][k]], faceNormals_[f]);
        mesh.triangles.push_back(corners);
    }
    return mesh;
}

}  // namespace weft::mesh
