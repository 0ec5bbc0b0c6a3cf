#include "ClothRenderer.h"

#include <QImage>
#include <algorithm>
#include <cmath>
#include <string>

namespace weft::editor {

namespace {

// Surface vertex: position, normal, texture coordinate, strain.
constexpr int kSurfaceFloats = 9;
// Point and line vertex: position, colour, point size (device pixels).
constexpr int kColoredFloats = 7;

const char* const kSurfaceVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aUv;
layout(location = 3) in float aStrain;
uniform mat4 uView;
uniform mat4 uProjection;
out vec3 vNormal;
out vec3 vViewPosition;
out vec2 vUv;
out float vStrain;
void main() {
    vec4 viewPosition = uView * vec4(aPosition, 1.0);
    vViewPosition = viewPosition.xyz;
    vNormal = mat3(uView) * aNormal;
    vUv = aUv;
    vStrain = aStrain;
    gl_Position = uProjection * viewPosition;
}
)";

const char* const kSurfaceFragmentHead = R"(#version 330 core
in vec3 vNormal;
in vec3 vViewPosition;
in vec2 vUv;
in float vStrain;
uniform int uMode;  // 0 colour, 1 texture, 2 heat map, 3 unlit colour (edges)
uniform vec3 uColor;
uniform sampler2D uTexture;
uniform float uStrainRange;
out vec4 fragColor;
)";

const char* const kSurfaceFragmentBody = R"(
vec3 heat(float t) {
    t = clamp(t, 0.0, 1.0);
    return clamp(vec3(1.5 - abs(4.0 * t - 3.0), 1.5 - abs(4.0 * t - 2.0),
                      1.5 - abs(4.0 * t - 1.0)), 0.0, 1.0);
}
void main() {
    if (uMode == 3) {
        fragColor = vec4(uColor, 1.0);
        return;
    }
    vec3 base = uColor;
    if (uMode == 1) base = texture(uTexture, vUv).rgb;
    else if (uMode == 2) base = heat(abs(vStrain) / uStrainRange);
    fragColor = vec4(shade(base, vNormal, vViewPosition, true), 1.0);
}
)";

const char* const kPointVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aColor;
layout(location = 2) in float aSize;
uniform mat4 uViewProjection;
uniform float uDepthBias;
out vec3 vColor;
void main() {
    gl_Position = uViewProjection * vec4(aPosition, 1.0);
    // Towards the eye, so that markers and lines on the surface are not buried in it.
    gl_Position.z -= uDepthBias * gl_Position.w;
    gl_PointSize = aSize;
    vColor = aColor;
}
)";

const char* const kPointFragment = R"(#version 330 core
in vec3 vColor;
uniform int uRound;
out vec4 fragColor;
void main() {
    vec3 color = vColor;
    if (uRound == 1) {
        vec2 c = gl_PointCoord * 2.0 - 1.0;
        float r2 = dot(c, c);
        if (r2 > 1.0) discard;
        if (r2 > 0.5) color *= 0.3;  // a dark rim reads on light and dark alike
    }
    fragColor = vec4(color, 1.0);
}
)";

const Vec3 kEdgeColor(0.12f, 0.10f, 0.10f);
const Vec3 kSpringColor(0.78f, 0.84f, 0.92f);
const Vec3 kParticleColor(0.93f, 0.93f, 0.93f);
const Vec3 kPinColor(0.90f, 0.12f, 0.12f);
const Vec3 kSelectedColor(1.0f, 0.85f, 0.10f);
const Vec3 kDraggedColor(0.20f, 0.80f, 1.0f);

// Sizes in widget pixels.
constexpr float kParticleSize = 4.0f;
constexpr float kPinSize = 10.0f;
constexpr float kDraggedSize = 12.0f;
constexpr float kSelectedSize = 14.0f;

void pushVertex(std::vector<float>& data, const Vec3& p, const Vec3& color, float size) {
    data.insert(data.end(), {p.x(), p.y(), p.z(), color.x(), color.y(), color.z(), size});
}

void setupColoredAttributes(GlFunctions& gl) {
    const int stride = kColoredFloats * sizeof(float);
    gl.glEnableVertexAttribArray(0);
    gl.glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
    gl.glEnableVertexAttribArray(1);
    gl.glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride,
                             reinterpret_cast<const void*>(3 * sizeof(float)));
    gl.glEnableVertexAttribArray(2);
    gl.glVertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, stride,
                             reinterpret_cast<const void*>(6 * sizeof(float)));
}

}  // namespace

std::vector<Vec3> smoothVertexNormals(const std::vector<Vec3>& positions,
                                      const std::vector<std::array<Index, 3>>& triangles) {
    const auto n = static_cast<Index>(positions.size());
    std::vector<Vec3> normals(positions.size(), Vec3::Zero());
    for (const auto& t : triangles) {
        if (t[0] < 0 || t[1] < 0 || t[2] < 0 || t[0] >= n || t[1] >= n || t[2] >= n) continue;
        // The cross product's length is twice the triangle's area: summing it unnormalised
        // weights each triangle by its area.
        const Vec3 areaNormal =
            (positions[t[1]] - positions[t[0]]).cross(positions[t[2]] - positions[t[0]]);
        for (Index v : t) normals[v] += areaNormal;
    }
    for (Vec3& normal : normals) {
        const Real length = normal.norm();
        normal = length > Real(1e-20) ? Vec3(normal / length) : Vec3(Vec3::UnitZ());
    }
    return normals;
}

Vec3 heatColor(float t) {
    t = std::clamp(t, 0.0f, 1.0f);
    const auto band = [t](float centre) {
        return std::clamp(1.5f - std::abs(4.0f * t - centre), 0.0f, 1.0f);
    };
    return {band(3.0f), band(2.0f), band(1.0f)};
}

ClothRenderer::ClothRenderer(GlFunctions& gl) : gl_(gl) {
    const std::string fragment =
        std::string(kSurfaceFragmentHead) + kShadeGlsl + kSurfaceFragmentBody;
    buildShaderProgram(surfaceProgram_, "cloth surface", kSurfaceVertex, fragment.c_str());
    buildShaderProgram(pointProgram_, "cloth points and lines", kPointVertex, kPointFragment);

    surfaceVao_.create();
    surfaceVao_.bind();
    surfaceVertices_.create();
    surfaceVertices_.setUsagePattern(QOpenGLBuffer::StreamDraw);
    surfaceVertices_.bind();
    const int stride = kSurfaceFloats * sizeof(float);
    const int sizes[] = {3, 3, 2, 1};
    int offset = 0;
    for (int a = 0; a < 4; ++a) {
        gl_.glEnableVertexAttribArray(a);
        gl_.glVertexAttribPointer(a, sizes[a], GL_FLOAT, GL_FALSE, stride,
                                  reinterpret_cast<const void*>(offset * sizeof(float)));
        offset += sizes[a];
    }
    // The vertex array records the index buffer bound while it is bound.
    surfaceIndices_.create();
    surfaceIndices_.bind();
    surfaceVao_.release();

    coloredVao_.create();
    coloredVao_.bind();
    coloredVertices_.create();
    coloredVertices_.setUsagePattern(QOpenGLBuffer::StreamDraw);
    coloredVertices_.bind();
    setupColoredAttributes(gl_);
    coloredVao_.release();
}

ClothRenderer::~ClothRenderer() = default;

void ClothRenderer::setTexture(const QImage& image) {
    texture_.reset();
    if (image.isNull()) return;
    // QOpenGLTexture puts the image's first (top) row at t = 0, but texture coordinates,
    // like the grid builder's, put v = 0 at the bottom of the image.
    auto texture = std::make_unique<QOpenGLTexture>(image.mirrored());
    texture->setMinificationFilter(QOpenGLTexture::LinearMipMapLinear);
    texture->setMagnificationFilter(QOpenGLTexture::Linear);
    texture_ = std::move(texture);
}

void ClothRenderer::draw(const ClothFrame& frame, const ViewOptions& options,
                         const CameraMatrices& camera, const ParticleHighlights& highlights,
                         float pixelRatio) {
    if (frame.empty()) return;
    if (!frame.triangles.empty()) {
        uploadSurface(frame, options.strainHeatMap);
        drawSurface(options, camera);
    }
    // A cloth of springs alone would otherwise show nothing but its pins.
    if (options.springs || frame.triangles.empty()) drawSprings(frame, options, camera);
    drawParticles(frame, options, camera, highlights, pixelRatio);
}

void ClothRenderer::uploadSurface(const ClothFrame& frame, bool withStrain) {
    const std::size_t n = frame.positions.size();
    const std::vector<Vec3> normals = smoothVertexNormals(frame.positions, frame.triangles);
    std::vector<Real> strain;
    if (withStrain) strain = vertexStrain(frame, n);
    const bool hasUv = frame.uv.size() == n;
    const bool hasStrain = strain.size() == n;
    // Across a texture seam a particle is drawn once per uv (ClothFrame::seamSurface).
    const TexturedSurface& seams = frame.seamSurface;
    const bool split = seams.vertexCount() > 0 &&
                       std::all_of(seams.particle.begin(), seams.particle.end(),
                                   [n](Index p) { return p >= 0 && std::size_t(p) < n; });
    const std::size_t vertices = split ? seams.vertexCount() : n;

    std::vector<float> data;
    data.reserve(vertices * kSurfaceFloats);
    for (std::size_t k = 0; k < vertices; ++k) {
        const auto p = split ? std::size_t(seams.particle[k]) : k;
        const Vec3& x = frame.positions[p];
        const Vec3& nn = normals[p];
        const Vec2 t = split ? seams.uv[k] : hasUv ? frame.uv[p] : Vec2::Zero();
        data.insert(data.end(), {x.x(), x.y(), x.z(), nn.x(), nn.y(), nn.z(), t.x(), t.y(),
                                 hasStrain ? strain[p] : 0.0f});
    }
    surfaceVao_.bind();
    surfaceVertices_.bind();
    surfaceVertices_.allocate(data.data(), static_cast<int>(data.size() * sizeof(float)));

    // Indices change only with the topology (tearing, a new cloth).
    if (uploadedTopology_ != frame.topologyVersion ||
        uploadedTriangles_ != frame.triangles.size()) {
        std::vector<std::uint32_t> indices;
        indices.reserve(frame.triangles.size() * 3);
        const auto count = static_cast<Index>(vertices);
        const auto addTriangle = [&](const auto& t) {
            if (std::any_of(t.begin(), t.end(),
                            [count](auto v) { return Index(v) < 0 || Index(v) >= count; }))
                return;  // never let the driver read past the vertex buffer
            for (auto v : t) indices.push_back(static_cast<std::uint32_t>(v));
        };
        if (split)
            for (const auto& t : seams.triangles) addTriangle(t);
        else
            for (const auto& t : frame.triangles) addTriangle(t);
        surfaceIndices_.bind();
        surfaceIndices_.allocate(indices.data(),
                                 static_cast<int>(indices.size() * sizeof(std::uint32_t)));
        indexCount_ = static_cast<int>(indices.size());
        // Texture coordinates, like the topology, change only with a new cloth.
        uvTiles_ = hasUv && std::any_of(frame.uv.begin(), frame.uv.end(), [](const Vec2& t) {
                       return t.x() < 0 || t.x() > 1 || t.y() < 0 || t.y() > 1;
                   });
        uploadedTopology_ = frame.topologyVersion;
        uploadedTriangles_ = frame.triangles.size();
    }
    surfaceVao_.release();
}

void ClothRenderer::drawSurface(const ViewOptions& options, const CameraMatrices& camera) {
    surfaceProgram_.bind();
    setMatrixUniform(gl_, surfaceProgram_, "uView", camera.view.data());
    setMatrixUniform(gl_, surfaceProgram_, "uProjection", camera.projection.data());
    surfaceProgram_.setUniformValue("uStrainRange",
                                    static_cast<float>(std::max(options.strainRange, 1e-6)));
    surfaceProgram_.setUniformValue("uColor", options.clothColor.x(), options.clothColor.y(),
                                    options.clothColor.z());
    int mode = 0;
    if (options.strainHeatMap) {
        mode = 2;
    } else if (texture_) {
        mode = 1;
        // Coordinates within [0, 1] clamp, so that filtering at the cloth's border does not
        // bleed in the opposite edge of the image; coordinates beyond it tile the image.
        texture_->setWrapMode(uvTiles_ ? QOpenGLTexture::Repeat : QOpenGLTexture::ClampToEdge);
        texture_->bind(0);
        surfaceProgram_.setUniformValue("uTexture", 0);
    }
    surfaceProgram_.setUniformValue("uMode", mode);

    surfaceVao_.bind();
    if (options.wireframe) {
        // The filled surface steps back so that its edges win the depth test.
        gl_.glEnable(GL_POLYGON_OFFSET_FILL);
        gl_.glPolygonOffset(1.0f, 1.0f);
    }
    gl_.glDrawElements(GL_TRIANGLES, indexCount_, GL_UNSIGNED_INT, nullptr);
    if (options.wireframe) {
        gl_.glDisable(GL_POLYGON_OFFSET_FILL);
        surfaceProgram_.setUniformValue("uMode", 3);
        surfaceProgram_.setUniformValue("uColor", kEdgeColor.x(), kEdgeColor.y(), kEdgeColor.z());
        gl_.glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
        gl_.glDrawElements(GL_TRIANGLES, indexCount_, GL_UNSIGNED_INT, nullptr);
        gl_.glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    }
    surfaceVao_.release();
    if (mode == 1) texture_->release(0);
    surfaceProgram_.release();
}

void ClothRenderer::uploadColoredVertices(const std::vector<float>& data) {
    coloredVertices_.bind();
    coloredVertices_.allocate(data.data(), static_cast<int>(data.size() * sizeof(float)));
}

void ClothRenderer::drawSprings(const ClothFrame& frame, const ViewOptions& options,
                                const CameraMatrices& camera) {
    const auto n = static_cast<Index>(frame.positions.size());
    const bool heat = options.strainHeatMap && frame.springStrain.size() == frame.springs.size();
    const float range = static_cast<float>(std::max(options.strainRange, 1e-6));
    std::vector<float> data;
    data.reserve(frame.springs.size() * 2 * kColoredFloats);
    for (std::size_t s = 0; s < frame.springs.size(); ++s) {
        const auto [i, j] = frame.springs[s];
        if (i < 0 || j < 0 || i >= n || j >= n) continue;
        const Vec3 color = heat ? heatColor(std::abs(frame.springStrain[s]) / range) : kSpringColor;
        pushVertex(data, frame.positions[i], color, 1.0f);
        pushVertex(data, frame.positions[j], color, 1.0f);
    }
    if (data.empty()) return;

    const Mat4 viewProjection = camera.projection * camera.view;
    pointProgram_.bind();
    setMatrixUniform(gl_, pointProgram_, "uViewProjection", viewProjection.data());
    pointProgram_.setUniformValue("uDepthBias", 1e-4f);
    pointProgram_.setUniformValue("uRound", 0);
    coloredVao_.bind();
    uploadColoredVertices(data);
    gl_.glDrawArrays(GL_LINES, 0, static_cast<int>(data.size() / kColoredFloats));
    coloredVao_.release();
    pointProgram_.release();
}

void ClothRenderer::drawParticles(const ClothFrame& frame, const ViewOptions& options,
                                  const CameraMatrices& camera,
                                  const ParticleHighlights& highlights, float pixelRatio) {
    const std::size_t n = frame.positions.size();
    const auto isHighlighted = [&](std::size_t p) {
        const auto index = static_cast<Index>(p);
        return highlights.selected == index || highlights.dragged == index;
    };
    std::vector<float> data;
    // Drawn in order of importance: later points win where they overlap.
    if (options.particles) {
        for (std::size_t p = 0; p < n; ++p) {
            const bool pinned = p < frame.pinned.size() && frame.pinned[p];
            if (!pinned && !isHighlighted(p)) {
                pushVertex(data, frame.positions[p], kParticleColor, kParticleSize * pixelRatio);
            }
        }
    }
    for (std::size_t p = 0; p < n && p < frame.pinned.size(); ++p) {
        if (frame.pinned[p] && !isHighlighted(p)) {
            pushVertex(data, frame.positions[p], kPinColor, kPinSize * pixelRatio);
        }
    }
    const auto addHighlight = [&](std::optional<Index> p, const Vec3& color, float size) {
        if (p && *p >= 0 && static_cast<std::size_t>(*p) < n) {
            pushVertex(data, frame.positions[*p], color, size * pixelRatio);
        }
    };
    addHighlight(highlights.selected, kSelectedColor, kSelectedSize);
    addHighlight(highlights.dragged, kDraggedColor, kDraggedSize);
    if (data.empty()) return;

    const Mat4 viewProjection = camera.projection * camera.view;
    pointProgram_.bind();
    setMatrixUniform(gl_, pointProgram_, "uViewProjection", viewProjection.data());
    // Enough to lift a marker's whole disc above a surface seen at a slant.
    pointProgram_.setUniformValue("uDepthBias", 8e-4f);
    pointProgram_.setUniformValue("uRound", 1);
    gl_.glEnable(GL_PROGRAM_POINT_SIZE);
    gl_.glDepthFunc(GL_LEQUAL);
    coloredVao_.bind();
    uploadColoredVertices(data);
    gl_.glDrawArrays(GL_POINTS, 0, static_cast<int>(data.size() / kColoredFloats));
    coloredVao_.release();
    gl_.glDepthFunc(GL_LESS);
    gl_.glDisable(GL_PROGRAM_POINT_SIZE);
    pointProgram_.release();
}

}  // namespace weft::editor
