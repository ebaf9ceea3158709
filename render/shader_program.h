// GLSL programs loaded from files in shaders/. Compile and link failures throw sk::Error naming
// the file and the driver's log (which carries the line numbers).
#pragma once
#include <string>

namespace sk::render {

// Folder the shaders are read from: $SCULPTKIT_SHADER_DIR, else "shaders" next to the executable
// (or ../share/sculptkit/shaders), else the source tree's shaders/ (SK_SHADER_DIR).
std::string find_shader_dir(const std::string& executable_path);

class ShaderProgram {
 public:
  ShaderProgram() = default;
  // Inputs: folder, vertex and fragment shader file names. Needs a current GL context.
  ShaderProgram(const std::string& dir, const std::string& vertex_file, const std::string& fragment_file);
  ~ShaderProgram();
  ShaderProgram(ShaderProgram&& other) noexcept;
  ShaderProgram& operator=(ShaderProgram&& other) noexcept;
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  void use() const;
  // Uniform setters by name (missing uniforms are ignored, as GL does).
  void set(const char* name, const float* mat4) const;
  void set(const char* name, float x, float y, float z) const;
  void set(const char* name, float x, float y, float z, float w) const;
  void set(const char* name, bool value) const;

 private:
  unsigned id_ = 0;
};

}  // namespace sk::render
