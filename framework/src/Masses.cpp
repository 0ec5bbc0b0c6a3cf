// Particle masses from the scene's mass mode.
//
// Lumped area: a particle carries the cloth that surrounds it, so a refined region is not
// heavier than a coarse one of the same size. On a grid each quad gives a quarter of its
// area to each of its corners (the four corners of the cloth weigh alike, whichever way the
// quads are split into triangles); elsewhere each triangle gives a third of its area to
// each corner. Sums run in double so that a large cloth's total stays exact to float.

#include <weft/ClothBuilder.h>

#include <Eigen/Geometry>
#include <cmath>
#include <sstream>
#include <vector>

namespace weft {

namespace {

bool isIntactGrid(const Cloth& cloth) {
    return cloth.gridRows >= 2 && cloth.gridCols >= 2 &&
           std::size_t(cloth.gridRows) * std::size_t(cloth.gridCols) == cloth.particleCount();
}

std::vector<double> gridLumpedAreas(const Cloth& cloth) {
    std::vector<double> area(cloth.particleCount(), 0.0);
    const int cols = cloth.gridCols;
    for (int r = 0; r + 1 < cloth.gridRows; ++r) {
        for (int c = 0; c + 1 < cols; ++c) {
            const Index a = r * cols + c, b = a + 1, d = a + cols + 1, e = a + cols;
            // Half the cross product of the diagonals: the area of a planar quad.
            const Vec3d ad = cloth.x[d].cast<double>() - cloth.x[a].cast<double>();
            const Vec3d eb = cloth.x[b].cast<double>() - cloth.x[e].cast<double>();
            const double quarter = 0.5 * ad.cross(eb).norm() / 4.0;
            for (Index corner : {a, b, d, e}) area[corner] += quarter;
        }
    }
    return area;
}

std::vector<double> lumpedAreas(const Cloth& cloth) {
    if (isIntactGrid(cloth)) return gridLumpedAreas(cloth);
    std::vector<double> area(cloth.particleCount(), 0.0);
    for (std::size_t t = 0; t < cloth.triangles.size(); ++t) {
        const auto& tri = cloth.triangles.v[t];
        for (Index c : tri)
            if (c < 0 || std::size_t(c) >= area.size())
                throw BuildError("cloth", "cloth masses: triangle " + std::to_string(t) +
                                              " uses vertex " + std::to_string(c) + " of " +
                                              std::to_string(area.size()));
        const Vec3d p0 = cloth.x[tri[0]].cast<double>();
        const Vec3d e1 = cloth.x[tri[1]].cast<double>() - p0;
        const Vec3d e2 = cloth.x[tri[2]].cast<double>() - p0;
        const double third = 0.5 * e1.cross(e2).norm() / 3.0;
        for (Index c : tri) area[c] += third;
    }
    return area;
}

void requirePositive(const char* name, double value, const char* unit) {
    if (!std::isfinite(value) || value <= 0) {
        std::ostringstream text;
        text << "cloth " << name << " must be finite and > 0 " << unit << " (got " << value << ")";
        throw BuildError("cloth", text.str());
    }
}

std::vector<double> totalMasses(const Cloth& cloth, double total) {
    const std::size_t n = cloth.particleCount();
    std::vector<double> share = lumpedAreas(cloth);
    // A particle without area (on no triangle, or only on flat ones) would get no mass and
    // could not move; it gets the mean share of the others instead.
    double sum = 0;
    std::size_t withArea = 0;
    for (double a : share)
        if (a > 0) {
            sum += a;
            ++withArea;
        }
    if (withArea == 0) return std::vector<double>(n, total / double(n));
    const double mean = sum / double(withArea);
    for (double& a : share)
        if (!(a > 0)) {
            a = mean;
            sum += mean;
        }
    for (double& a : share) a *= total / sum;
    return share;
}

std::vector<double> densityMasses(const Cloth& cloth, double density) {
    if (cloth.triangles.empty())
        throw BuildError("cloth",
                         "cloth density needs triangles to measure area; this cloth has none "
                         "(use mass or vertex_mass)");
    std::vector<double> masses = lumpedAreas(cloth);
    for (double& m : masses) m *= density;
    return masses;
}

std::vector<double> perVertexMasses(const Cloth& cloth, const MassSpec& spec) {
    const std::size_t n = cloth.particleCount();
    if (spec.perVertex.empty()) {
        requirePositive("vertex_mass", spec.value, "kg");
        return std::vector<double>(n, spec.value);
    }
    if (spec.perVertex.size() != n)
        throw BuildError("cloth", "cloth vertex_mass lists " +
                                      std::to_string(spec.perVertex.size()) + " masses for " +
                                      std::to_string(n) + " particles");
    return spec.perVertex;
}

}  // namespace

void assignMasses(Cloth& cloth, const MassSpec& spec) {
    const std::size_t n = cloth.particleCount();
    if (n == 0) throw BuildError("cloth", "cloth masses: the cloth has no particles");
    std::vector<double> masses;
    switch (spec.mode) {
    case MassSpec::Mode::Total:
        requirePositive("mass", spec.value, "kg");
        masses = totalMasses(cloth, spec.value);
        break;
    case MassSpec::Mode::Density:
        requirePositive("density", spec.value, "kg/m^2");
        masses = densityMasses(cloth, spec.value);
        break;
    case MassSpec::Mode::PerVertex: masses = perVertexMasses(cloth, spec); break;
    }
    cloth.mass.resize(n);
    cloth.invMass.resize(n);
    for (std::size_t p = 0; p < n; ++p) {
        const Real m = Real(masses[p]);
        // Checked after rounding to float: a mass that underflows or overflows float is as
        // unusable as a negative one.
        if (!std::isfinite(m) || !(m > 0) || !std::isfinite(Real(1) / m)) {
            std::ostringstream text;
            text << "cloth masses: particle " << p << " gets mass " << masses[p]
                 << " kg; every mass must be finite and > 0";
            if (spec.mode == MassSpec::Mode::Density)
                text << " (a particle on no triangle has no area to weigh)";
            throw BuildError("cloth", text.str());
        }
        cloth.mass[p] = m;
        cloth.invMass[p] = Real(1) / m;
    }
}

}  // namespace weft
