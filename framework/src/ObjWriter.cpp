#include <weft/AtomicFile.h>
#include <weft/ObjWriter.h>
#include <weft/TexturedSurface.h>

#include <cstdio>

namespace weft {

std::string clothToObj(const Cloth& cloth, const std::string& comment) {
    std::string out;
    out.reserve(cloth.particleCount() * 96 + cloth.triangles.size() * 40);
    if (!comment.empty()) out += "# " + comment + "\n";
    char line[160];
    for (const Vec3& p : cloth.x) {
        std::snprintf(line, sizeof line, "v %.9g %.9g %.9g\n", p.x(), p.y(), p.z());
        out += line;
    }
    // A uv per surface vertex: one per particle, and more where a seam gives a particle
    // several (TexturedSurface.h); the `v` lines stay the particles, in the file's order.
    const TexturedSurface surface = texturedSurface(cloth);
    for (const Vec2& t : surface.uv) {
        std::snprintf(line, sizeof line, "vt %.9g %.9g\n", t.x(), t.y());
        out += line;
    }
    for (const Vec3& n : vertexNormals(cloth)) {
        std::snprintf(line, sizeof line, "vn %.6g %.6g %.6g\n", n.x(), n.y(), n.z());
        out += line;
    }
    // OBJ indices are 1-based; position and normal are the particle's, the texture
    // coordinate the surface vertex's (the same number without seams).
    for (std::size_t k = 0; k < cloth.triangles.size(); ++k) {
        const auto& t = cloth.triangles.v[k];
        const auto& s = surface.triangles[k];
        std::snprintf(line, sizeof line, "f %d/%u/%d %d/%u/%d %d/%u/%d\n", t[0] + 1, s[0] + 1,
                      t[0] + 1, t[1] + 1, s[1] + 1, t[1] + 1, t[2] + 1, s[2] + 1, t[2] + 1);
        out += line;
    }
    return out;
}

void writeObj(const std::filesystem::path& file, const Cloth& cloth, const std::string& comment) {
    writeFileAtomically(file, clothToObj(cloth, comment));
}

}  // namespace weft
