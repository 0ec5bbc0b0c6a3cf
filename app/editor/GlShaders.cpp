#include "GlShaders.h"

#include <stdexcept>
#include <string>

namespace weft::editor {

void buildShaderProgram(QOpenGLShaderProgram& program, const char* name, const char* vertexSource,
                        const char* fragmentSource) {
    const auto fail = [&](const char* stage) {
        throw std::runtime_error(std::string("viewport: the ") + name + " " + stage +
                                 " failed: " + program.log().toStdString());
    };
    if (!program.addShaderFromSourceCode(QOpenGLShader::Vertex, vertexSource)) {
        fail("vertex shader");
    }
    if (!program.addShaderFromSourceCode(QOpenGLShader::Fragment, fragmentSource)) {
        fail("fragment shader");
    }
    if (!program.link()) fail("program link");
}

const char* const kShadeGlsl = R"(
vec3 shade(vec3 base, vec3 normal, vec3 viewPosition, bool twoSided) {
    vec3 n = normalize(normal);
    if (twoSided && !gl_FrontFacing) n = -n;
    vec3 toEye = normalize(-viewPosition);
    vec3 key = normalize(vec3(-0.35, 0.65, 0.68));
    vec3 fill = normalize(vec3(0.6, -0.15, 0.8));
    float diffuse = max(dot(n, key), 0.0);
    float fillDiffuse = max(dot(n, fill), 0.0);
    float specular = pow(max(dot(n, normalize(key + toEye)), 0.0), 40.0);
    return base * (0.22 + 0.68 * diffuse + 0.22 * fillDiffuse) + vec3(0.12 * specular);
}
)";

void setMatrixUniform(GlFunctions& gl, QOpenGLShaderProgram& program, const char* name,
                      const float* columnMajor) {
    gl.glUniformMatrix4fv(program.uniformLocation(name), 1, GL_FALSE, columnMajor);
}

}  // namespace weft::editor
