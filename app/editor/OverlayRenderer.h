#pragma once
// Draws what components show through the Overlay role: lines, arrows and points, on top of
// the scene (no depth test: a wind arrow or a vortex axis stays visible through the cloth).
// Needs a current OpenGL 3.3 core context for its whole life.

#include "GlShaders.h"
#include "OrbitCamera.h"

#include <weft/Overlay.h>

#include <QOpenGLBuffer>
#include <QOpenGLShaderProgram>
#include <QOpenGLVertexArrayObject>
#include <vector>

namespace weft::editor {

class OverlayRenderer {
public:
    explicit OverlayRenderer(GlFunctions& gl);  // throws std::runtime_error (shaders)
    ~OverlayRenderer();
    OverlayRenderer(const OverlayRenderer&) = delete;
    OverlayRenderer& operator=(const OverlayRenderer&) = delete;

    void draw(const OverlayShapes& shapes, const CameraMatrices& camera, float devicePixelRatio);

    // The two strokes of an arrow's head at `to`, in the plane facing the eye: a fifth of the
    // arrow long, 25 degrees off the shaft. Each pair of points is a line.
    static std::vector<Vec3> arrowHead(const Vec3& from, const Vec3& to, const Vec3& eye);

private:
    void drawArrays(const std::vector<float>& data, unsigned mode);

    GlFunctions& gl_;
    QOpenGLShaderProgram program_;
    QOpenGLVertexArrayObject vao_;
    QOpenGLBuffer vertices_{QOpenGLBuffer::VertexBuffer};
};

}  // namespace weft::editor
