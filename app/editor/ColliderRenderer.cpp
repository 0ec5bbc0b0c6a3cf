#include "ColliderRenderer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <utility>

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
    // Models are rotations with per-axis scales along the mesh's own normals (sphere: uniform,
    // box: face normals on the axes, plane: its normal column is unscaled), so the normal
    // only needs renormalising.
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
    // A plane is seen from both sides; solids only from outside, whatever their winding.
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

constexpr float kPi = 3.14159265358979f;

// Counter-clockwise around a unit square.
constexpr std::array<std::pair<float, float>, 4> kSquareCorners{
    {{-1.f, -1.f}, {1.f, -1.f}, {1.f, 1.f}, {-1.f, 1.f}}};

void pushVertex(std::vector<float>& v, const Vec3& p, const Vec3& n) {
    v.insert(v.end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z()});
}

// Any unit vector perpendicular to n.
Vec3 perpendicular(const Vec3& n) {
    const Vec3 other = std::abs(n.x()) < 0.9f ? Vec3::UnitX() : Vec3::UnitY();
    return n.cross(other).normalized();
}

}  // namespace

float ColliderRenderer::gridStep(float extent) {
    const float e = std::max(extent, 1e-3f);
    return 0.25f * std::pow(10.0f, std::round(std::log10(e)));
}

ColliderRenderer::ColliderRenderer(GlFunctions& gl) : gl_(gl) {
    const std::string fragment = std::string(kFragmentHead) + kShadeGlsl + kFragmentBody;
    buildShaderProgram(program_, "collider", kVertex, fragment.c_str());

    // A unit quad in the local xz plane, normal +y.
    {
        std::vector<float> v;
        const Vec3 up = Vec3::UnitY();
        for (const auto& [x, z] : kSquareCorners) pushVertex(v, Vec3(x, 0, z), up);
        createMesh(quad_, v, {0, 1, 2, 0, 2, 3});
    }
    // A unit sphere: its normals are its positions.
    {
        constexpr int slices = 48, stacks = 24;
        std::vector<float> v;
        std::vector<std::uint32_t> indices;
        for (int i = 0; i <= stacks; ++i) {
            const float theta = kPi * static_cast<float>(i) / stacks;
            for (int j = 0; j <= slices; ++j) {
                const float phi = 2.0f * kPi * static_cast<float>(j) / slices;
                const Vec3 p(std::sin(theta) * std::cos(phi), std::cos(theta),
                             std::sin(theta) * std::sin(phi));
                pushVertex(v, p, p);
            }
        }
        for (int i = 0; i < stacks; ++i) {
            for (int j = 0; j < slices; ++j) {
                const auto a = static_cast<std::uint32_t>(i * (slices + 1) + j);
                const auto b = a + slices + 1;
                indices.insert(indices.end(), {a, b, a + 1, a + 1, b, b + 1});
            }
        }
        createMesh(sphere_, v, indices);
    }
    // A cube from -1 to 1, four vertices per face so that each face keeps its own normal.
    {
        std::vector<float> v;
        std::vector<std::uint32_t> indices;
        for (int axis = 0; axis < 3; ++axis) {
            for (float sign : {-1.0f, 1.0f}) {
                Vec3 n = Vec3::Zero();
                n[axis] = sign;
                const Vec3 u = Vec3::Unit((axis + 1) % 3), w = Vec3::Unit((axis + 2) % 3);
                const auto base = static_cast<std::uint32_t>(v.size() / 6);
                for (const auto& [a, b] : kSquareCorners) pushVertex(v, n + a * u + b * w, n);
                indices.insert(indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
            }
        }
        createMesh(box_, v, indices);
    }
}

ColliderRenderer::~ColliderRenderer() = default;

void ColliderRenderer::createMesh(Mesh& mesh, const std::vector<float>& vertices,
                                  const std::vector<std::uint32_t>& indices) {
    mesh.vao.create();
    mesh.vao.bind();
    mesh.vertices.create();
    mesh.vertices.bind();
    mesh.vertices.allocate(vertices.data(), static_cast<int>(vertices.size() * sizeof(float)));
    const int stride = 6 * sizeof(float);
    gl_.glEnableVertexAttribArray(0);
    gl_.glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
    gl_.glEnableVertexAttribArray(1);
    gl_.glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride,
                              reinterpret_cast<const void*>(3 * sizeof(float)));
    mesh.indices.create();
    mesh.indices.bind();
    mesh.indices.allocate(indices.data(),
                          static_cast<int>(indices.size() * sizeof(std::uint32_t)));
    mesh.indexCount = static_cast<int>(indices.size());
    mesh.vao.release();
}

void ColliderRenderer::drawMesh(Mesh& mesh, const Mat4& model, const Vec3& color) {
    setMatrixUniform(gl_, program_, "uModel", model.data());
    program_.setUniformValue("uColor", color.x(), color.y(), color.z());
    mesh.vao.bind();
    gl_.glDrawElements(GL_TRIANGLES, mesh.indexCount, GL_UNSIGNED_INT, nullptr);
    mesh.vao.release();
}

void ColliderRenderer::draw(const std::vector<ColliderShape>& shapes, const Vec3& focus,
                            float extent, const CameraMatrices& camera, const Vec3& background) {
    if (shapes.empty()) return;
    program_.bind();
    setMatrixUniform(gl_, program_, "uView", camera.view.data());
    setMatrixUniform(gl_, program_, "uProjection", camera.projection.data());
    program_.setUniformValue("uBackground", background.x(), background.y(), background.z());
    const float size = std::max(extent, 1e-3f);

    for (const ColliderShape& shape : shapes) {
        Mat4 model = Mat4::Identity();
        switch (shape.kind) {
        case ColliderShape::Kind::None: break;
        case ColliderShape::Kind::Plane: {
            const Vec3 n = shape.normal.norm() > 0 ? Vec3(shape.normal.normalized())
                                                   : Vec3(Vec3::UnitY());
            const Vec3 u = perpendicular(n), v = n.cross(u);
            // Centred under what is looked at, so that however far the cloth has moved the
            // ground around it is drawn; the grid stays fixed to the plane's own point.
            const Vec3 centre = focus - n * n.dot(focus - shape.center);
            const float halfSize = std::max(50.0f * size, 10.0f);
            model.block<3, 1>(0, 0) = u * halfSize;
            model.block<3, 1>(0, 1) = n;
            model.block<3, 1>(0, 2) = v * halfSize;
            model.block<3, 1>(0, 3) = centre;
            program_.setUniformValue("uGrid", 1);
            program_.setUniformValue("uGridOrigin", shape.center.x(), shape.center.y(),
                                     shape.center.z());
            program_.setUniformValue("uGridU", u.x(), u.y(), u.z());
            program_.setUniformValue("uGridV", v.x(), v.y(), v.z());
            program_.setUniformValue("uGridStep", gridStep(size));
            program_.setUniformValue("uFocus", centre.x(), centre.y(), centre.z());
            program_.setUniformValue("uFadeRadius", std::max(6.0f * size, 3.0f));
            drawMesh(quad_, model, kPlaneColor);
            program_.setUniformValue("uGrid", 0);
            break;
        }
        case ColliderShape::Kind::Sphere:
            model.block<3, 3>(0, 0) *= shape.radius;
            model.block<3, 1>(0, 3) = shape.center;
            drawMesh(sphere_, model, kSolidColor);
            break;
        case ColliderShape::Kind::Box:
            model.block<3, 3>(0, 0) = shape.halfExtents.asDiagonal();
            model.block<3, 1>(0, 3) = shape.center;
            drawMesh(box_, model, kSolidColor);
            break;
        }
    }
    program_.release();
}

}  // namespace weft::editor
