#pragma once
// Draws the colliders of a frame: a plane as a large quad with a grid that fades into the
// background, a sphere as a tessellated sphere, a box as a box. Needs a current OpenGL 3.3
// core context for its whole life.

#include "GlShaders.h"
#include "OrbitCamera.h"

#include <weft/Collider.h>

#include <QOpenGLBuffer>
#include <QOpenGLShaderProgram>
#include <QOpenGLVertexArrayObject>
#include <vector>

namespace weft::editor {

class ColliderRenderer {
public:
    explicit ColliderRenderer(GlFunctions& gl);  // throws std::runtime_error (shaders)
    ~ColliderRenderer();
    ColliderRenderer(const ColliderRenderer&) = delete;
    ColliderRenderer& operator=(const ColliderRenderer&) = delete;

    // focus: the centre of what is looked at (a plane's quad is centred under it); extent:
    // the size of the scene there, m, which sets the quad's size and the grid's spacing.
    void draw(const std::vector<ColliderShape>& shapes, const Vec3& focus, float extent,
              const CameraMatrices& camera, const Vec3& background);

    // The spacing of the ground grid for a scene of that extent: a quarter of the power of
    // ten nearest to it (0.25 m for a cloth of 1 to 3 m).
    static float gridStep(float extent);

private:
    struct Mesh {
        QOpenGLVertexArrayObject vao;
        QOpenGLBuffer vertices{QOpenGLBuffer::VertexBuffer};
        QOpenGLBuffer indices{QOpenGLBuffer::IndexBuffer};
        int indexCount = 0;
    };
    // vertices: position and normal, interleaved.
    void createMesh(Mesh& mesh, const std::vector<float>& vertices,
                    const std::vector<std::uint32_t>& indices);
    void drawMesh(Mesh& mesh, const Mat4& model, const Vec3& color);

    GlFunctions& gl_;
    QOpenGLShaderProgram program_;
    Mesh quad_, sphere_, box_;
};

}  // namespace weft::editor
