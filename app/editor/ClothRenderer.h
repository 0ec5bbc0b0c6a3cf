#pragma once
// Draws a ClothFrame: the shaded two-sided surface (its colour, the scene's texture or the
// strain heat map), and on request its triangle edges, its springs and its particles; pins
// are always marked. Needs a current OpenGL 3.3 core context for its whole life.

#include "ClothFrame.h"
#include "GlShaders.h"
#include "OrbitCamera.h"
#include "ViewOptions.h"

#include <QOpenGLBuffer>
#include <QOpenGLShaderProgram>
#include <QOpenGLTexture>
#include <QOpenGLVertexArrayObject>
#include <memory>
#include <optional>
#include <vector>

class QImage;

namespace weft::editor {

// Smooth vertex normals from a frame's positions and triangles: the area-weighted sum of
// the incident triangles' normals, normalised; +z for a vertex no triangle (or only
// degenerate ones) touches.
std::vector<Vec3> smoothVertexNormals(const std::vector<Vec3>& positions,
                                      const std::vector<std::array<Index, 3>>& triangles);

// The heat map's colours for t in [0, 1] (clamped): dark blue, cyan, yellow, dark red.
Vec3 heatColor(float t);

// Particles drawn apart from the others.
struct ParticleHighlights {
    std::optional<Index> selected;  // the pin the arrow keys move
    std::optional<Index> dragged;   // held by the mouse
};

class ClothRenderer {
public:
    explicit ClothRenderer(GlFunctions& gl);  // throws std::runtime_error (shaders)
    ~ClothRenderer();
    ClothRenderer(const ClothRenderer&) = delete;
    ClothRenderer& operator=(const ClothRenderer&) = delete;

    // The cloth's texture; a null image removes it (the cloth colour is drawn instead).
    void setTexture(const QImage& image);
    bool hasTexture() const { return texture_ != nullptr; }

    // pixelRatio: device pixels per widget pixel, for point sizes.
    void draw(const ClothFrame& frame, const ViewOptions& options, const CameraMatrices& camera,
              const ParticleHighlights& highlights, float pixelRatio);

private:
    void uploadSurface(const ClothFrame& frame, bool withStrain);
    void drawSurface(const ViewOptions& options, const CameraMatrices& camera);
    void drawSprings(const ClothFrame& frame, const ViewOptions& options,
                     const CameraMatrices& camera);
    void drawParticles(const ClothFrame& frame, const ViewOptions& options,
                       const CameraMatrices& camera, const ParticleHighlights& highlights,
                       float pixelRatio);
    // Uploads position + colour vertices to the point-and-line buffer.
    void uploadColoredVertices(const std::vector<float>& data);

    GlFunctions& gl_;
    QOpenGLShaderProgram surfaceProgram_;
    QOpenGLShaderProgram pointProgram_;
    QOpenGLVertexArrayObject surfaceVao_;
    QOpenGLBuffer surfaceVertices_{QOpenGLBuffer::VertexBuffer};
    QOpenGLBuffer surfaceIndices_{QOpenGLBuffer::IndexBuffer};
    QOpenGLVertexArrayObject coloredVao_;
    QOpenGLBuffer coloredVertices_{QOpenGLBuffer::VertexBuffer};
    std::unique_ptr<QOpenGLTexture> texture_;

    std::optional<std::uint64_t> uploadedTopology_;
    std::size_t uploadedTriangles_ = 0;
    int indexCount_ = 0;
    bool uvTiles_ = false;  // some texture coordinate lies outside [0, 1]
};

}  // namespace weft::editor
