// buildCloth: the scene's `cloth:` description turned into the arrays the simulation runs on.
// Geometry first (grid or mesh), then the generated springs, then the scene's own springs,
// then masses; the result is checked once more so that no component ever sees a cloth with
// an index out of range.

#include <weft/ClothBuilder.h>

#include <cmath>
#include <iomanip>
#include <sstream>

namespace weft {

namespace {

void validateClass(const char* name, const SpringClassSpec& springClass) {
    if (!springClass.enabled) return;
    auto fail = [&](const char* parameter, double value) {
        std::ostringstream text;
        text << "cloth springs." << name << "." << parameter << " must be finite and >= 0 (got "
             << value << ")";
        throw BuildError("cloth", text.str());
    };
    if (!std::isfinite(springClass.stiffness) || springClass.stiffness < 0)
        fail("stiffness", springClass.stiffness);
    if (!std::isfinite(springClass.damping) || springClass.damping < 0)
        fail("damping", springClass.damping);
}

void addAuthoredSprings(Cloth& cloth, const std::vector<AuthoredSpring>& list) {
    const std::size_t n = cloth.particleCount();
    for (std::size_t e = 0; e < list.size(); ++e) {
        const AuthoredSpring& s = list[e];
        auto fail = [&](const std::string& what) {
            std::ostringstream text;
            text << "cloth springs.list entry " << e << " [" << s.i << ", " << s.j << ", "
                 << s.stiffness << ", " << s.restLength << ", " << s.damping << "]: " << what;
            throw BuildError("cloth", text.str());
        };
        for (Index p : {s.i, s.j})
            if (p < 0 || std::size_t(p) >= n)
                fail("vertex " + std::to_string(p) + " is out of range (the cloth has " +
                     std::to_string(n) + " particles, 0 to " + std::to_string(n - 1) + ")");
        if (s.i == s.j) fail("a spring needs two distinct vertices");
        if (!std::isfinite(s.stiffness) || s.stiffness < 0)
            fail("stiffness must be finite and >= 0");
        if (!std::isfinite(s.restLength) || s.restLength <= 0)
            fail("rest length must be finite and > 0");
        if (!std::isfinite(s.damping) || s.damping < 0) fail("damping must be finite and >= 0");
        cloth.springs.add(s.i, s.j, Real(s.restLength), Real(s.stiffness), Real(s.damping),
                          SpringKind::Structural);
    }
}

// Refused before anything is allocated, with what it would take: a grid of a few billion
// vertices passes every other check, then takes the machine down while it is filled in.
void checkGridFits(const GridSpec& grid, const ClothSpec& spec) {
    requireMemory("cloth.grid",
                  "cloth.grid: " + std::to_string(grid.rows) + " x " + std::to_string(grid.cols) +
                      " = " + std::to_string(std::int64_t(grid.rows) * std::int64_t(grid.cols)) +
                      " vertices",
                  gridClothBytes(grid, spec));
}

// The mesh is read by then (its size bounded by the file's), but its springs, masses and the
// simulation's copy are still to come, and they are most of it.
void checkMeshClothFits(const Cloth& geometry, const std::filesystem::path& file,
                        const ClothSpec& spec) {
    requireMemory("cloth.mesh",
                  "cloth.mesh: the cloth from '" + file.string() + "' (" +
                      std::to_string(geometry.particleCount()) + " vertices, " +
                      std::to_string(geometry.triangles.size()) + " triangles)",
                  meshClothBytes(geometry.particleCount(), geometry.triangles.size(), spec));
}

std::string pointText(const Vec3& p) {
    std::ostringstream text;
    text << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
    return text.str();
}

// The cloth runs in single precision: a value that is finite in the scene's double can
// round to infinity or zero on the way in (a mesh coordinate past 3.4e38, an edge whose
// length overflows, a density that gives a particle 1e-40 kg). Such a cloth would be
// non-finite before its first step; it is refused here, naming what rounded badly.
void checkSinglePrecision(const Cloth& cloth) {
    for (std::size_t p = 0; p < cloth.particleCount(); ++p)
        if (!cloth.x[p].allFinite())
            throw BuildError("cloth", "cloth: vertex " + std::to_string(p) + " is at " +
                                          pointText(cloth.x[p]) +
                                          " in single precision; sizes, origins and mesh "
                                          "coordinates must stay within +-3.4e38 m");
    const SpringArrays& s = cloth.springs;
    for (std::size_t k = 0; k < s.size(); ++k) {
        if (std::isfinite(s.restLength[k]) && s.restLength[k] > 0 &&
            std::isfinite(s.stiffness[k]) && std::isfinite(s.damping[k]))
            continue;
        std::ostringstream text;
        text << "cloth: the spring between vertices " << s.i[k] << " " << pointText(cloth.x[s.i[k]])
             << " and " << s.j[k] << " " << pointText(cloth.x[s.j[k]]) << " has rest length "
             << s.restLength[k] << " m, stiffness " << s.stiffness[k] << " N/m and damping "
             << s.damping[k]
             << " N s/m in single precision; each must be finite and the rest length > 0";
        throw BuildError("cloth", text.str());
    }
    for (std::size_t p = 0; p < cloth.particleCount(); ++p) {
        if (std::isnormal(cloth.mass[p]) && cloth.mass[p] > 0 && std::isfinite(cloth.invMass[p]))
            continue;
        std::ostringstream text;
        text << "cloth: vertex " << p << " gets a mass of " << cloth.mass[p]
             << " kg in single precision; the cloth's mass, density or vertex_mass must give "
                "every particle between 1.2e-38 and 3.4e38 kg";
        throw BuildError("cloth", text.str());
    }
}

}  // namespace

Cloth buildCloth(const ClothSpec& spec, const std::filesystem::path& baseDirectory) {
    return buildCloth(spec, baseDirectory, nullptr);
}

Cloth buildCloth(const ClothSpec& spec, const std::filesystem::path& baseDirectory,
                 BuildNotes* notes) {
    const bool hasGrid = spec.grid.has_value();
    const bool hasMesh = !spec.mesh.empty();
    if (hasGrid == hasMesh)
        throw BuildError("cloth", hasGrid ? "cloth: give either a grid or a mesh, not both"
                                          : "cloth: neither a grid nor a mesh is given");
    validateClass("structural", spec.structural);
    validateClass("shear", spec.shear);
    validateClass("bend", spec.bend);

    Cloth cloth;
    if (hasGrid) {
        checkGridFits(*spec.grid, spec);
        cloth = buildGridGeometry(*spec.grid);
        addGridSprings(cloth, *spec.grid, spec);
    } else {
        std::filesystem::path file(spec.mesh);
        if (file.is_relative()) file = baseDirectory / file;
        cloth = loadMeshGeometry(file, notes);
        checkMeshClothFits(cloth, file, spec);
        addMeshSprings(cloth, spec);
    }
    addAuthoredSprings(cloth, spec.springList);
    assignMasses(cloth, spec.mass);

    const std::string problem = cloth.checkConsistency();
    if (!problem.empty())
        throw BuildError("cloth", "cloth: the built cloth is inconsistent: " + problem);
    checkSinglePrecision(cloth);
    return cloth;
}

}  // namespace weft
