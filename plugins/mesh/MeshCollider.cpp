#include "MeshCollider.h"

#include "MeshFeatures.h"
#include "OverlappingParts.h"

#include <weft/ClothBuilder.h>
#include <weft/MemoryBudget.h>

#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <numbers>
#include <utility>

namespace weft::mesh {

namespace {

// Below this distance from the surface a direction from the nearest point is mostly rounding;
// the surface's own normal is used instead.
constexpr Real kOnSurface = 1e-7f;

// A step off the surface, as a fraction of the mesh's size: a point that far beyond a surface
// point is on the side the surface faces.
constexpr Real kOffSurface = 1e-5f;
// Buried triangles passed over before the nearest surface point is taken as the way out.
constexpr int kWaysOut = 16;

// What load() builds from a mesh of `vertices` and `triangles`, from above, so that a mesh
// too large for the machine is refused before it is: the placed copy of the vertices and
// triangles and the edge map that finds whether it is closed (a tree node of about 64 bytes
// per directed edge), the hierarchy (its own copies, the order, at most two nodes per
// triangle with their winding summaries of 56 bytes), the pseudo-normals (a face normal and
// three edge normals per triangle, one per corner) and the drawn mesh (three corners with a
// normal each per triangle).
double meshColliderBytes(std::size_t vertices, std::size_t triangles) {
    const double v = double(vertices), t = double(triangles);
    const double vertex = sizeof(Vec3), triangle = sizeof(TriangleBvh::Triangle);
    const double placed = v * vertex + t * triangle + 3 * t * 64;
    const double hierarchy = v * vertex + t * (triangle + sizeof(std::uint32_t) + sizeof(Vec3)) +
                             2 * t * (sizeof(TriangleBvh::Node) + 56);
    const double normals = t * 4 * vertex + v * vertex;
    const double drawn = t * (3 * 2 * vertex + 3 * sizeof(std::uint32_t));
    return placed + hierarchy + normals + drawn;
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
        geometry = loadMeshGeometry(path, nullptr, RepeatedTriangles::KeepReversed);
        requireMemory("file",
                      "the mesh '" + path.string() + "' (" +
                          std::to_string(geometry.particleCount()) + " vertices, " +
                          std::to_string(geometry.triangles.size()) + " triangles)",
                      meshColliderBytes(geometry.particleCount(), geometry.triangles.size()));
    } catch (const BuildError& error) {
        throw ParameterError(name(), "file", error.what());
    }
    std::vector<Vec3> vertices = geometry.x;
    for (Vec3& v : vertices) v = (v.cast<double>().cwiseProduct(scale_)).cast<Real>();
    std::vector<TriangleBvh::Triangle> triangles = geometry.triangles.v;
    // A mirroring scale turns the winding inside out.
    if (scale_.x() * scale_.y() * scale_.z() < 0)
        for (auto& t : triangles) std::swap(t[1], t[2]);

    // Closed: every edge is used as often in one direction as in the other (parts that share
    // a face use its edges twice each way); manifold: exactly once each way.
    std::map<std::pair<Index, Index>, int> uses;
    for (const auto& t : triangles)
        for (int k = 0; k < 3; ++k) ++uses[{t[k], t[(k + 1) % 3]}];
    bool closed = !uses.empty(), manifold = true;
    for (const auto& [edge, count] : uses) {
        const auto back = uses.find({edge.second, edge.first});
        const int backCount = back == uses.end() ? 0 : back->second;
        if (count != backCount) {
            closed = manifold = false;
            break;
        }
        if (count != 1) manifold = false;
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

    bvh_ = TriangleBvh(std::move(vertices), std::move(triangles));
    normals_ = PseudoNormals(bvh_.vertices(), bvh_.triangles());
    winding_ = WindingNumber(bvh_);
    closed_ = closed;
    windingDecides_ = closed && !pseudoNormalsTellInside(bvh_, normals_, winding_, manifold);
    Vec3 low = Vec3::Zero(), high = Vec3::Zero();
    if (!bvh_.vertices().empty()) low = high = bvh_.vertices()[0];
    for (const Vec3& v : bvh_.vertices()) {
        low = low.cwiseMin(v);
        high = high.cwiseMax(v);
    }
    offSurface_ = kOffSurface * (high - low).norm();
    std::function<bool(const Vec3&)> inside;
    if (windingDecides_) inside = [this](const Vec3& p) { return windingInside(p); };
    features_ = meshFeatures(bvh_, normals_, closed_, inside);
    loadedFile_ = file_;
    loadedScale_ = scale_;
}

bool MeshCollider::windingInside(const Vec3& p, bool onSurface) const {
    // Outside the box around the mesh, the surface winds round nothing.
    if (!bvh_.contains(p)) return false;
    // On a face the face itself counts 0 and the rest of its part 1/2: a point of the
    // solid's surface has a generalized winding number of 1/2 on a face, 1/4 or 3/4 on an
    // edge; one of a face buried in another part, or shared by two, has 1 or more.
    if (onSurface) return winding_.generalized(p) >= 0.875;
    return winding_.inside(p);
}

std::optional<TriangleBvh::Nearest> MeshCollider::nearestWayOut(const Vec3& p) const {
    constexpr Real kAnywhere = std::numeric_limits<Real>::infinity();
    const std::optional<TriangleBvh::Nearest> first = bvh_.nearest(p, kAnywhere);
    std::vector<std::size_t> buried;
    std::optional<TriangleBvh::Nearest> at = first;
    for (int round = 0; at && round < kWaysOut; ++round) {
        const Vec3 beyond = at->point + offSurface_ * normals_.at(*at, bvh_.triangles());
        if (!windingInside(beyond)) return at;
        buried.push_back(at->triangle);
        at = bvh_.nearest(p, kAnywhere, buried);
    }
    return first;
}

std::optional<SurfacePoint> MeshCollider::nearest(const Vec3& p, Real within) const {
    std::optional<TriangleBvh::Nearest> at = bvh_.nearest(p, within);
    bool inside = false;
    if (windingDecides_) {
        // The winding number says; inside, the way out is not through a face buried in
        // another part.
        if (windingInside(p, at && !(at->distance > kOnSurface))) {
            inside = true;
            at = nearestWayOut(p);
        }
    } else if (!at && closed_ && bvh_.contains(p)) {
        // A point deep inside a closed solid is inside however far the surface is.
        at = bvh_.nearest(p, std::numeric_limits<Real>::infinity());
    }
    if (!at) return std::nullopt;
    const Vec3 towards = p - at->point;
    const Vec3 surfaceNormal = normals_.at(*at, bvh_.triangles());
    if (!windingDecides_) inside = closed_ && towards.dot(surfaceNormal) < 0;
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
    const Vec3 face = normals_.face(hit->triangle);
    if (closed_) {
        // Leaving a solid is no contact: the path started inside it. So is crossing a face
        // buried inside another part, which only a path from inside the solid meets first.
        if ((to - from).dot(face) >= 0) return std::nullopt;
        if (windingDecides_ && windingInside(from)) return std::nullopt;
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
            corners[k] = mesh.addVertex(vertices[triangles[f][k]], normals_.face(f));
        mesh.triangles.push_back(corners);
    }
    return mesh;
}

}  // namespace weft::mesh
