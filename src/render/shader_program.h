// A linked GLSL program. Compile and link failures throw with the stage and the info log.
#pragma once

#include <stdexcept>
#include <string>

#include <glad/gl.h>

namespace gd {

class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Attribute locations shared by every shader (layout(location = N) in the GLSL).
enum AttribLocation : GLuint {
  kAttribPosition = 0,
  kAttribNormal = 1,
  kAttribColor = 2,
  kAttribUv = 3
};

class ShaderProgram {
 public:
  // name is for messages ("mesh"); sources are the embedded files without #version. `defines`
  // ("#define X 1\n" lines) go between #version and the source, for shader variants.
  ShaderProgram(const std::string& name, const char* vertex_source, const char* fragment_source,
                const std::string& defines = "");
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  GLuint id() const { return program_; }
  // Looked up once after linking; a uniform the compiler removed is an error, not a silent -1.
  GLint uniform(const char* name) const;

 private:
  std::string name_;
  GLuint program_ = 0;
};

}  // namespace gd
