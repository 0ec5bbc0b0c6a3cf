// A USD stage in its text form (.usda), which Blender, Houdini, Maya, Omniverse and usdview
// open: one Mesh prim per exported mesh under the default prim `/Weft`, its points (and
// normals) sampled at every frame as time codes 0, 1, ... at the export's frame rate, and the
// cloth's texture coordinates as the `st` primvar. The cloth's points are its particles in
// the mesh file's vertex order; across a texture seam the uvs are given per face corner.
// A collider that never moves is written once, without time samples.

#include "AnimatedMeshes.h"
#include "AnimationWriters.h"

#include <weft/AtomicFile.h>

#include <cctype>
#include <cstdio>
#include <set>
#include <string>

namespace weft {

namespace {

// A prim name is an identifier: letters, digits and underscores, not starting with a digit.
std::string primName(const std::string& name, std::set<std::string>& taken) {
    std::string out;
    for (unsigned char c : name) out += std::isalnum(c) ? char(c) : '_';
    if (out.empty() || std::isdigit(static_cast<unsigned char>(out.front()))) out = "_" + out;
    std::string unique = out;
    for (int k = 2; !taken.insert(unique).second; ++k) unique = out + "_" + std::to_string(k);
    return unique;
}

std::string number(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.9g", value);
    return text;
}

void appendVec3s(std::string& out, const std::vector<Vec3>& values) {
    out += '[';
    char text[96];
    for (std::size_t k = 0; k < values.size(); ++k) {
        std::snprintf(text, sizeof text, "%s(%.9g, %.9g, %.9g)", k ? ", " : "", values[k].x(),
                      values[k].y(), values[k].z());
        out += text;
    }
    out += ']';
}

void appendVec2s(std::string& out, const std::vector<Vec2>& values) {
    out += '[';
    char text[64];
    for (std::size_t k = 0; k < values.size(); ++k) {
        std::snprintf(text, sizeof text, "%s(%.9g, %.9g)", k ? ", " : "", values[k].x(),
                      values[k].y());
        out += text;
    }
    out += ']';
}

// `TYPE NAME = [...] (METADATA)`, or when it moves `TYPE NAME (METADATA)` and then
// `TYPE NAME.timeSamples = { 0: [...], 1: [...], }`.
void appendSampled(std::string& out, const std::string& declaration,
                   const std::vector<std::vector<Vec3>>& frames, bool animated,
                   const std::string& metadata = {}) {
    const std::string parenthesised =
        metadata.empty() ? "" : " (\n            " + metadata + "\n        )";
    if (!animated) {
        out += "        " + declaration + " = ";
        appendVec3s(out, frames.front());
        out += parenthesised + "\n";
        return;
    }
    if (!metadata.empty()) out += "        " + declaration + parenthesised + "\n";
    out += "        " + declaration + ".timeSamples = {\n";
    for (std::size_t f = 0; f < frames.size(); ++f) {
        out += "            " + std::to_string(f) + ": ";
        appendVec3s(out, frames[f]);
        out += ",\n";
    }
    out += "        }\n";
}

void appendMesh(std::string& out, const MeshAnimation& mesh, const std::string& name,
                bool isCloth) {
    const bool animated = mesh.animated();
    out += "\n    def Mesh \"" + name + "\"\n    {\n";
    out += "        uniform bool doubleSided = " + std::string(isCloth ? "1" : "0") + "\n";
    out += "        uniform token orientation = \"rightHanded\"\n";
    out += "        uniform token subdivisionScheme = \"none\"\n";
    out += "        int[] faceVertexCounts = [";
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) out += t ? ", 3" : "3";
    out += "]\n        int[] faceVertexIndices = [";
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k)
            out += (t || k ? ", " : "") + std::to_string(mesh.triangles[t][k]);
    out += "]\n";
    appendSampled(out, "point3f[] points", mesh.positions, animated);
    appendSampled(out, "normal3f[] normals", mesh.normals, animated, "interpolation = \"vertex\"");
    if (!mesh.cornerUV.empty()) {
        out += "        texCoord2f[] primvars:st = ";
        appendVec2s(out, mesh.cornerUV);
        out += " (\n            interpolation = \"faceVarying\"\n        )\n";
    } else if (!mesh.uv.empty()) {
        out += "        texCoord2f[] primvars:st = ";
        appendVec2s(out, mesh.uv);
        out += " (\n            interpolation = \"vertex\"\n        )\n";
    }
    out += "    }\n";
}

class UsdaWriter final : public AnimationWriter {
public:
    UsdaWriter(std::filesystem::path file, const ExportOptions& options)
        : file_(std::move(file)),
          options_(options),
          meshes_(options.withColliders, Seams::PerCorner) {}

    void addFrame(const Cloth& cloth, const std::vector<ColliderSurface>& colliders) override {
        meshes_.add(cloth, colliders);
    }

    void finish() override {
        const std::string rate = number(options_.frameRate);
        std::string out = "#usda 1.0\n(\n    defaultPrim = \"Weft\"\n";
        out += "    doc = \"A cloth simulated by Weft\"\n";
        out += "    endTimeCode = " + std::to_string(std::max(0, meshes_.frames() - 1)) + "\n";
        out += "    framesPerSecond = " + rate + "\n";
        out += "    metersPerUnit = 1\n";
        out += "    startTimeCode = 0\n";
        out += "    timeCodesPerSecond = " + rate + "\n";
        out += "    upAxis = \"Y\"\n)\n\ndef Xform \"Weft\"\n{";
        std::set<std::string> taken;
        for (std::size_t m = 0; m < meshes_.meshes().size(); ++m) {
            const MeshAnimation& mesh = meshes_.meshes()[m];
            if (mesh.vertexCount() == 0) continue;
            appendMesh(out, mesh, primName(mesh.name, taken), m == 0);
        }
        out += "}\n";
        writeFileAtomically(file_, out);
    }

    int frames() const override { return meshes_.frames(); }

private:
    std::filesystem::path file_;
    ExportOptions options_;
    AnimatedMeshes meshes_;
};

}  // namespace

std::unique_ptr<AnimationWriter> makeUsdaWriter(const std::filesystem::path& file,
                                                const ExportOptions& options) {
    return std::make_unique<UsdaWriter>(file, options);
}

}  // namespace weft
