// buildCloth: the scene's `cloth:` description turned into the arrays the simulation runs on.
// Geometry first (grid or mesh), then the generated springs, then the scene's own springs,
// then masses; the result is checked once more so that no component ever sees a cloth with
// an index out of range.

#include <weft/ClothBuilder.h>

#include <cmath>
#include <sstream>

namespace weft {

namespace {

void validateClass(const char* name, const SpringClassSpec& springClass) {
    if (!springClass.enabled) return;
    auto fail = [&](const char* parameter, double value) {
        std::ostringstream text;
        text << "cloth springs." << name << "." << parameter << " must be finite and >= 0 (got "
             << value << ")";
        throw BuildError(text.str());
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
            throw BuildError(text.str());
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

}  // namespace

Cloth buildCloth(const ClothSpec& spec, const std::filesystem::path& baseDirectory) {
    const bool hasGrid = spec.grid.has_value();
    const bool hasMesh = !spec.mesh.empty();
    if (hasGrid == hasMesh)
        throw BuildError(hasGrid ? "cloth: give either a grid or a mesh, not both"
                                 : "cloth: neither a grid nor a mesh is given");
    validateClass("structural", spec.structural);
    validateClass("shear", spec.shear);
    validateClass("bend", spec.bend);

    Cloth cloth;
    if (hasGrid) {
        cloth = buildGridGeometry(*spec.grid);
        addGridSprings(cloth, *spec.grid, spec);
    } else {
        std::filesystem::path file(spec.mesh);
        if (file.is_relative()) file = baseDirectory / file;
        cloth = loadMeshGeometry(file);
        addMeshSprings(cloth, spec);
    }
    addAuthoredSprings(cloth, spec.springList);
    assignMasses(cloth, spec.mass);

    const std::string problem = cloth.checkConsistency();
    if (!problem.empty()) throw BuildError("cloth: the built cloth is inconsistent: " + problem);
    return cloth;
}

}  // namespace weft
