#pragma once
// Draws the surfaces that components show through the Drawable role (RenderMesh): solids
// shaded, ground planes with a grid that fades into the background. The meshes are in world
// space; each is uploaded once and kept while the frame holds the same mesh. Needs a current
// OpenGL 3.3 core context for its whole life.

#include "GlShaders.h"
#include "OrbitCamera.h"

#include <weft/RenderMesh.h>

#include <QOpenGLBuffer>
#include <QOpenGLShaderProgram>
#include <QOpenGLVertexArrayObject>
#include <memory>
#include <vector>

namespace weft::editor {

class SurfaceRenderer {
public:
    explicit SurfaceRenderer(GlFunctions& gl);  // throws std::runtime_error (shaders)
    ~SurfaceRenderer();
    SurfaceRenderer(const SurfaceRenderer&) = delete;
    SurfaceRenderer& operator=(const SurfaceRenderer&) = delete;

    // focus: the centre of what is looked at (a ground's grid fades with the distance from
    // it); extent: the size of the scene there, m, which sets the grid's spacing.
    void draw(const std::vector<std::shared_ptr<const RenderMesh>>& surfaces, const Vec3& focus,
              float extent, const CameraMatrices& camera, const Vec3& background);

    // The spacing of the ground grid for a scene of that extent: a quarter of the power of
    // ten nearest to it (0.25 m for a cloth of 1 to 3 m).
    static float gridStep(float extent);

    // The polygon offset the surfaces are drawn with (glPolygonOffset), behind the cloth.
    static constexpr float kDepthOffsetFactor = 2.0f;
    static constexpr float kDepthOffsetUnits = 8.0f;

private:
    struct Uploaded {
        std::shared_ptr<const RenderMesh> source;  // held: its address is the key
        QOpenGLVertexArrayObject vao;
        QOpenGLBuffer vertices{QOpenGLBuffer::VertexBuffer};
        QOpenGLBuffer indices{QOpenGLBuffer::IndexBuffer};
        int indexCount = 0;
    };
    std::unique_ptr<Uploaded> upload(const std::shared_ptr<const RenderMesh>& mesh);
    void drawGround(const RenderMesh& mesh, const Vec3& focus, float extent);

    GlFunctions& gl_;
    QOpenGLShaderProgram program_;
    std::vector<std::unique_ptr<Uploaded>> uploaded_;
};

}  // namespace weft::editor
