#include "OverlayRenderer.h"

#include <cmath>

namespace weft::editor {

namespace {

const char* const kVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aColor;
uniform mat4 uViewProjection;
uniform float uPointSize;
out vec3 vColor;
void main() {
    gl_Position = uViewProjection * vec4(aPosition, 1.0);
    gl_PointSize = uPointSize;
    vColor = aColor;
}
)";

const char* const kFragment = R"(#version 330 core
in vec3 vColor;
out vec4 fragColor;
void main() { fragColor = vec4(vColor, 1.0); }
)";

constexpr int kFloatsPerVertex = 6;  // position, colour
constexpr float kPointSize = 8.0f;   // widget pixels

void push(std::vector<float>& data, const Vec3& p, const Vec3& color) {
    data.insert(data.end(), {p.x(), p.y(), p.z(), color.x(), color.y(), color.z()});
}

}  // namespace

OverlayRenderer::OverlayRenderer(GlFunctions& gl) : gl_(gl) {
    buildShaderProgram(program_, "overlay", kVertex, kFragment);
    vao_.create();
    vao_.bind();
    vertices_.create();
    vertices_.setUsagePattern(QOpenGLBuffer::StreamDraw);
    vertices_.bind();
    const int stride = kFloatsPerVertex * sizeof(float);
    gl_.glEnableVertexAttribArray(0);
    gl_.glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
    gl_.glEnableVertexAttribArray(1);
    gl_.glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride,
                              reinterpret_cast<const void*>(3 * sizeof(float)));
    vao_.release();
}

OverlayRenderer::~OverlayRenderer() = default;

std::vector<Vec3> OverlayRenderer::arrowHead(const Vec3& from, const Vec3& to, const Vec3& eye) {
    const Vec3 shaft = to - from;
    const Real length = shaft.norm();
    if (!(length > 0)) return {};
    const Vec3 along = shaft / length;
    // Across the shaft, facing the eye; any perpendicular when the eye looks along it.
    Vec3 across = along.cross(eye - to);
    if (!(across.norm() > Real(1e-6) * length)) across = along.unitOrthogonal();
    across.normalize();
    const Real head = Real(0.2) * length;
    const Real back = head * std::cos(Real(0.436)), side = head * std::sin(Real(0.436));
    return {to, to - back * along + side * across, to, to - back * along - side * across};
}

void OverlayRenderer::drawArrays(const std::vector<float>& data, unsigned mode) {
    if (data.empty()) return;
    vao_.bind();
    vertices_.bind();
    vertices_.allocate(data.data(), static_cast<int>(data.size() * sizeof(float)));
    gl_.glDrawArrays(mode, 0, static_cast<int>(data.size() / kFloatsPerVertex));
    vao_.release();
}

void OverlayRenderer::draw(const OverlayShapes& shapes, const CameraMatrices& camera,
                           float devicePixelRatio) {
    if (shapes.empty()) return;
    std::vector<float> lines, points;
    for (const OverlayShapes::Line& l : shapes.lines) {
        push(lines, l.from, l.color);
        push(lines, l.to, l.color);
    }
    for (const OverlayShapes::Line& a : shapes.arrows) {
        push(lines, a.from, a.color);
        push(lines, a.to, a.color);
        for (const Vec3& p : arrowHead(a.from, a.to, camera.eye)) push(lines, p, a.color);
    }
    for (const OverlayShapes::Point& p : shapes.points) push(points, p.at, p.color);

    const Mat4 viewProjection = camera.projection * camera.view;
    gl_.glDisable(GL_DEPTH_TEST);
    gl_.glEnable(GL_PROGRAM_POINT_SIZE);
    program_.bind();
    setMatrixUniform(gl_, program_, "uViewProjection", viewProjection.data());
    program_.setUniformValue("uPointSize", kPointSize * devicePixelRatio);
    drawArrays(lines, GL_LINES);
    drawArrays(points, GL_POINTS);
    program_.release();
    gl_.glEnable(GL_DEPTH_TEST);
}

}  // namespace weft::editor
