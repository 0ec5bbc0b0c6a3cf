#include "SurfaceRenderer.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace weft::editor {

namespace {

const char* const kVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
uniform mat4 uModel;
uniform mat4 uView;
uniform mat4 uProjection;
out vec3 vWorld;
out vec3 vNormal;
out vec3 vViewPosition;
void main() {
    vec4 world = uModel * vec4(aPosition, 1.0);
    vec4 viewPosition = uView * world;
    vWorld = world.xyz;
    vViewPosition = viewPosition.xyz;
    // Meshes are in world space (uModel is the identity): the normal only needs
    // renormalising.
    vNormal = mat3(uView) * normalize(mat3(uModel) * aNormal);
    gl_Position = uProjection * viewPosition;
}
)";

const char* const kFragmentHead = R"(#version 330 core
in vec3 vWorld;
in vec3 vNormal;
in vec3 vViewPosition;
uniform vec3 uColor;
uniform int uGrid;
uniform vec3 uGridOrigin;
uniform vec3 uGridU;
uniform vec3 uGridV;
uniform float uGridStep;
uniform vec3 uFocus;
uniform float uFadeRadius;
uniform vec3 uBackground;
out vec4 fragColor;
)";

const char* const kFragmentBody = R"(
void main() {
    vec3 base = uColor;
    if (uGrid == 1) {
        vec3 d = vWorld - uGridOrigin;
        vec2 g = vec2(dot(d, uGridU), dot(d, uGridV)) / uGridStep;
        vec2 fw = max(fwidth(g), vec2(1e-6));
        vec2 toLine = abs(fract(g - 0.5) - 0.5) / fw;
        float line = 1.0 - min(min(toLine.x, toLine.y), 1.0);
        // Lines closer than a few pixels apart would only shimmer.
        line *= 1.0 - smoothstep(0.1, 0.4, max(fw.x, fw.y));
        base = mix(base, base * 0.55, line);
    }
    // A ground is seen from both sides; solids only from outside, whatever their winding.
    vec3 color = shade(base, vNormal, vViewPosition, uGrid == 1);
    if (uGrid == 1) {
        float fade = smoothstep(0.2 * uFadeRadius, uFadeRadius, length(vWorld - uFocus));
        color = mix(color, uBackground, fade);
    }
    fragColor = vec4(color, 1.0);
}
)";

const Vec3 kPlaneColor(0.46f, 0.48f, 0.45f);
const Vec3 kSolidColor(0.36f, 0.50f, 0.72f);

// Any unit vector perpendicular to n.
Vec3 perpendicular(const Vec3& n) {
    const Vec3 other = std::abs(n.x()) < 0.9f ? Vec3::UnitX() : Vec3::UnitY();
    return n.cross(other).normalized();
}

}  // namespace

float SurfaceRenderer::gridStep(float extent) {
    const float e = std::max(extent, 1e-3f);
    return 0.25f * std::pow(10.0f, std::round(std::log10(e)));
}

SurfaceRenderer::SurfaceRenderer(GlFunctions& gl) : gl_(gl) {
    const std::string fragment = std::string(kFragmentHead) + kShadeGlsl + kFragmentBody;
    buildShaderProgram(program_, "surface", kVertex, fragment.c_str());
}

SurfaceRenderer::~SurfaceRenderer() = default;

std::unique_ptr<SurfaceRenderer::Uploaded> SurfaceRenderer::upload(
    const std::shared_ptr<const RenderMesh>& mesh) {
    auto gpu = std::make_unique<Uploaded>();
    gpu->source = mesh;
    std::vector<float> vertices;
    vertices.reserve(6 * mesh->positions.size());
    for (std::size_t k = 0; k < mesh->positions.size(); ++k) {
        const Vec3& p = mesh->positions[k];
        const Vec3 n = k < mesh->normals.size() ? mesh->normals[k] : Vec3(Vec3::UnitY());
        vertices.insert(vertices.end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z()});
    }
    // Indices past the vertices would read outside the buffer: such a triangle is dropped.
    std::vector<std::uint32_t> indices;
    indices.reserve(3 * mesh->triangles.size());
    const auto count = static_cast<std::uint32_t>(mesh->positions.size());
    for (const auto& t : mesh->triangles)
        if (t[0] < count && t[1] < count && t[2] < count)
            indices.insert(indices.end(), t.begin(), t.end());

    gpu->vao.create();
    gpu->vao.bind();
    gpu->vertices.create();
    gpu->vertices.bind();
    gpu->vertices.allocate(vertices.data(), static_cast<int>(vertices.size() * sizeof(float)));
    const int stride = 6 * sizeof(float);
    gl_.glEnableVertexAttribArray(0);
    gl_.glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
    gl_.glEnableVertexAttribArray(1);
    gl_.glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride,
                              reinterpret_cast<const void*>(3 * sizeof(float)));
    gpu->indices.create();
    gpu->indices.bind();
    gpu->indices.allocate(indices.data(), static_cast<int>(indices.size() * sizeof(std::uint32_t)));
    gpu->indexCount = static_cast<int>(indices.size());
    gpu->vao.release();
    return gpu;
}

void SurfaceRenderer::drawGround(const RenderMesh& mesh, const Vec3& focus, float extent) {
    // The grid lies on the mesh's plane, through its centre, so that it stays fixed to the
    // ground; it fades with the distance from the point under what is looked at.
    Vec3 centre = Vec3::Zero();
    for (const Vec3& p : mesh.positions) centre += p;
    centre /= static_cast<Real>(std::max<std::size_t>(mesh.positions.size(), 1));
    const Vec3 n =
        mesh.normals.empty() ? Vec3(Vec3::UnitY()) : Vec3(mesh.normals.front().normalized());
    const Vec3 u = perpendicular(n), v = n.cross(u);
    const Vec3 under = focus - n * n.dot(focus - centre);
    program_.setUniformValue("uGrid", 1);
    program_.setUniformValue("uGridOrigin", centre.x(), centre.y(), centre.z());
    program_.setUniformValue("uGridU", u.x(), u.y(), u.z());
    program_.setUniformValue("uGridV", v.x(), v.y(), v.z());
    program_.setUniformValue("uGridStep", gridStep(extent));
    program_.setUniformValue("uFocus", under.x(), under.y(), under.z());
    program_.setUniformValue("uFadeRadius", std::max(6.0f * extent, 3.0f));
    program_.setUniformValue("uColor", kPlaneColor.x(), kPlaneColor.y(), kPlaneColor.z());
}

void SurfaceRenderer::draw(const std::vector<std::shared_ptr<const RenderMesh>>& surfaces,
                           const Vec3& focus, float extent, const CameraMatrices& camera,
                           const Vec3& background) {
    // Keep what this frame still shows, upload what is new, let go of the rest.
    std::vector<std::unique_ptr<Uploaded>> current;
    for (const auto& mesh : surfaces) {
        auto known = std::find_if(uploaded_.begin(), uploaded_.end(),
                                  [&](const auto& u) { return u && u->source == mesh; });
        current.push_back(known != uploaded_.end() ? std::move(*known) : upload(mesh));
    }
    uploaded_ = std::move(current);
    if (uploaded_.empty()) return;

    program_.bind();
    const Mat4 identity = Mat4::Identity();
    setMatrixUniform(gl_, program_, "uModel", identity.data());
    setMatrixUniform(gl_, program_, "uView", camera.view.data());
    setMatrixUniform(gl_, program_, "uProjection", camera.projection.data());
    program_.setUniformValue("uBackground", background.x(), background.y(), background.z());
    const float size = std::max(extent, 1e-3f);
    // Pushed back in depth, by more where a surface is seen at a slant: a cloth lying on the
    // ground or on a solid, in the same plane to the last bit, is drawn over it rather than in
    // flickering stripes with it (depth fighting).
    gl_.glEnable(GL_POLYGON_OFFSET_FILL);
    gl_.glPolygonOffset(kDepthOffsetFactor, kDepthOffsetUnits);
    for (const auto& gpu : uploaded_) {
        if (gpu->source->surface == RenderMesh::Surface::Ground) {
            drawGround(*gpu->source, focus, size);
        } else {
            program_.setUniformValue("uGrid", 0);
            program_.setUniformValue("uColor", kSolidColor.x(), kSolidColor.y(), kSolidColor.z());
        }
        gpu->vao.bind();
        gl_.glDrawElements(GL_TRIANGLES, gpu->indexCount, GL_UNSIGNED_INT, nullptr);
        gpu->vao.release();
    }
    gl_.glPolygonOffset(0.0f, 0.0f);
    gl_.glDisable(GL_POLYGON_OFFSET_FILL);
    program_.setUniformValue("uGrid", 0);
    program_.release();
}

}  // namespace weft::editor
