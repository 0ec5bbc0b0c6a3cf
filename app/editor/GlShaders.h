#pragma once
// What the viewport's renderers share: the OpenGL 3.3 core functions they call, program
// building with an error that says which shader failed, and the lighting both use.

#include <QOpenGLFunctions_3_3_Core>
#include <QOpenGLShaderProgram>

namespace weft::editor {

using GlFunctions = QOpenGLFunctions_3_3_Core;

// Compiles and links; throws std::runtime_error naming the program and quoting the
// driver's log when either fails.
void buildShaderProgram(QOpenGLShaderProgram& program, const char* name, const char* vertexSource,
                        const char* fragmentSource);

// GLSL: `vec3 shade(vec3 base, vec3 normal, vec3 viewPosition, bool twoSided)`, in view
// space. A light above and to the left of the eye, a dim fill from the right and a little
// specular, all moving with the camera so that whatever one looks at is lit. Two-sided, the
// normal is flipped on back faces: cloth has two sides and both are seen.
extern const char* const kShadeGlsl;

// Uploads a column-major (Eigen) 4x4 matrix.
void setMatrixUniform(GlFunctions& gl, QOpenGLShaderProgram& program, const char* name,
                      const float* columnMajor);

}  // namespace weft::editor
