#include <weft/Cloth.h>

#include <Eigen/Geometry>
#include <atomic>
#include <cmath>
#include <sstream>

namespace weft {

const char* springKindName(SpringKind kind) {
    switch (kind) {
    case SpringKind::Structural: return "structural";
    case SpringKind::Shear: return "shear";
    case SpringKind::Bend: return "bend";
    }
    return "unknown";
}

namespace {
// Process-wide, so that two different cloths never carry the same stamp.
std::atomic<std::uint64_t> topologyStamps{0};
}  // namespace

void SpringArrays::touchTopology() {
    topologyRevision_ = topologyStamps.fetch_add(1, std::memory_order_relaxed) + 1;
}

void SpringArrays::reserve(std::size_t n) {
    i.reserve(n);
    j.reserve(n);
    restLength.reserve(n);
    stiffness.reserve(n);
    damping.reserve(n);
    kind.reserve(n);
}

void SpringArrays::clear() {
    i.clear();
    j.clear();
    restLength.clear();
    stiffness.clear();
    damping.clear();
    kind.clear();
    touchTopology();
}

void SpringArrays::add(Index a, Index b, Real rest, Real k, Real c, SpringKind springKind) {
    i.push_back(a);
    j.push_back(b);
    restLength.push_back(rest);
    stiffness.push_back(k);
    damping.push_back(c);
    kind.push_back(springKind);
    touchTopology();
}

namespace {
template <class T>
void swapRemove(std::vector<T>& values, std::size_t at) {
    values[at] = values.back();
    values.pop_back();
}
}  // namespace

void SpringArrays::remove(std::size_t s) {
    swapRemove(i, s);
    swapRemove(j, s);
    swapRemove(restLength, s);
    swapRemove(stiffness, s);
    swapRemove(damping, s);
    swapRemove(kind, s);
    touchTopology();
}

void TriangleArrays::remove(std::size_t t) {
    swapRemove(v, t);
    if (!cornerUV.empty()) swapRemove(cornerUV, t);
}

void Cloth::resize(std::size_t n) {
    x.resize(n, Vec3::Zero());
    v.resize(n, Vec3::Zero());
    force.resize(n, Vec3::Zero());
    restX.resize(n, Vec3::Zero());
    uv.resize(n, Vec2::Zero());
    mass.resize(n, Real(1));
    invMass.resize(n, Real(1));
}

Index Cloth::addParticle(const Vec3& p, Real m, const Vec2& t) {
    x.push_back(p);
    v.push_back(Vec3::Zero());
    force.push_back(Vec3::Zero());
    restX.push_back(p);
    uv.push_back(t);
    mass.push_back(m);
    invMass.push_back(m > 0 ? Real(1) / m : Real(0));
    return static_cast<Index>(x.size() - 1);
}

void Cloth::clearForces() {
    for (Vec3& f : force) f.setZero();
    acceleration.setZero();
}

void Cloth::removeSpring(std::size_t s) {
    springs.remove(s);
    ++removedSprings;
}

Real Cloth::strain(std::size_t s) const {
    const Real length = (x[springs.j[s]] - x[springs.i[s]]).norm();
    return length / springs.restLength[s] - Real(1);
}

std::string Cloth::checkConsistency() const {
    std::ostringstream out;
    const std::size_t n = x.size();
    if (v.size() != n || force.size() != n || restX.size() != n || uv.size() != n ||
        mass.size() != n || invMass.size() != n)
        out << "per-particle arrays differ in size; ";
    if (!color.empty() && color.size() != n)
        out << "vertex colours differ in number from particles; ";
    if (!triangles.cornerUV.empty() && triangles.cornerUV.size() != triangles.size())
        out << "corner texture coordinates differ in number from triangles; ";
    for (const VertexGroup& group : groups)
        for (Index p : group.vertices)
            if (p < 0 || std::size_t(p) >= n) {
                out << "group '" << group.name << "' names vertex " << p << " (" << n
                    << " particles); ";
                break;
            }
    const std::size_t m = springs.size();
    if (springs.j.size() != m || springs.restLength.size() != m || springs.stiffness.size() != m ||
        springs.damping.size() != m || springs.kind.size() != m)
        out << "spring arrays differ in size; ";
    for (std::size_t s = 0; s < m && s < springs.j.size(); ++s) {
        const Index a = springs.i[s], b = springs.j[s];
        if (a < 0 || b < 0 || std::size_t(a) >= n || std::size_t(b) >= n || a == b) {
            out << "spring " << s << " joins " << a << " and " << b << " (" << n << " particles); ";
            break;
        }
    }
    for (std::size_t t = 0; t < triangles.size(); ++t) {
        for (Index c : triangles.v[t]) {
            if (c < 0 || std::size_t(c) >= n) {
                out << "triangle " << t << " uses vertex " << c << " (" << n << " particles); ";
                t = triangles.size();
                break;
            }
        }
    }
    std::string text = out.str();
    if (text.size() >= 2) text.resize(text.size() - 2);
    return text;
}

std::vector<Vec3> vertexNormals(const Cloth& cloth) {
    std::vector<Vec3> normals(cloth.particleCount(), Vec3::Zero());
    for (const auto& t : cloth.triangles.v) {
        // The cross product's length is twice the area: summing it weights by area.
        const Vec3 n = (cloth.x[t[1]] - cloth.x[t[0]]).cross(cloth.x[t[2]] - cloth.x[t[0]]);
        for (Index c : t) normals[c] += n;
    }
    for (Vec3& n : normals) {
        const Real length = n.norm();
        n = length > Real(0) ? Vec3(n / length) : Vec3::UnitZ();
    }
    return normals;
}

}  // namespace weft
