#include "render/shader_program.h"

#include <GLFW/glfw3.h>

#include <cstdlib>
#include <filesystem>
#include <vector>

#include "core/base/atomic_file.h"
#include "core/base/error.h"

namespace sk::render {

namespace fs = std::filesystem;

std::string find_shader_dir(const std::string& executable_path) {
  if (const char* env = std::getenv("SCULPTKIT_SHADER_DIR"); env && *env) return env;
  std::error_code ec;
  const fs::path exe_dir = fs::canonical(executable_path, ec).parent_path();
  if (!ec) {
    for (const fs::path& candidate : {exe_dir / "shaders", exe_dir / ".." / "share" / "sculptkit" / "shaders"})
      if (fs::exists(candidate / "mesh.vert", ec)) return candidate.string();
  }
  return SK_SHADER_DIR;
}

namespace {

unsigned compile(GLenum type, const std::string& path) {
  const std::string source = read_file_bytes(path);
  const unsigned shader = glCreateShader(type);
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(static_cast<std::size_t>(std::max(length, 1)));
    glGetShaderInfoLog(shader, length, nullptr, log.data());
    glDeleteShader(shader);
    // Mesa logs "0:LINE(COL): error: …", which names the line in this file.
    throw Error(path, std::string("shader compile failed: ") + log.data());
  }
  return shader;
}

}  // namespace

ShaderProgram::ShaderProgram(const std::string& dir, const std::string& vertex_file,
                             const std::string& fragment_file) {
  const unsigned vs = compile(GL_VERTEX_SHADER, dir + "/" + vertex_file);
  unsigned fs_id = 0;
  try {
    fs_id = compile(GL_FRAGMENT_SHADER, dir + "/" + fragment_file);
  } catch (...) {
    glDeleteShader(vs);
    throw;
  }
  id_ = glCreateProgram();
  glAttachShader(id_, vs);
  glAttachShader(id_, fs_id);
  glLinkProgram(id_);
  glDeleteShader(vs);
  glDeleteShader(fs_id);
  GLint ok = 0;
  glGetProgramiv(id_, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    glGetProgramInfoLog(id_, sizeof log, nullptr, log);
    glDeleteProgram(id_);
    id_ = 0;
    throw Error(dir + "/" + vertex_file + " + " + fragment_file, std::string("shader link failed: ") + log);
  }
}

ShaderProgram::~ShaderProgram() {
  if (id_) glDeleteProgram(id_);
}

ShaderProgram::ShaderProgram(ShaderProgram&& other) noexcept : id_(other.id_) { other.id_ = 0; }

ShaderProgram& ShaderProgram::operator=(ShaderProgram&& other) noexcept {
  if (this != &other) {
    if (id_) glDeleteProgram(id_);
    id_ = other.id_;
    other.id_ = 0;
  }
  return *this;
}

void ShaderProgram::use() const { glUseProgram(id_); }

void ShaderProgram::set(const char* name, const float* mat4) const {
  glUniformMatrix4fv(glGetUniformLocation(id_, name), 1, GL_FALSE, mat4);
}
void ShaderProgram::set(const char* name, float x, float y, float z) const {
  glUniform3f(glGetUniformLocation(id_, name), x, y, z);
}
void ShaderProgram::set(const char* name, float x, float y, float z, float w) const {
  glUniform4f(glGetUniformLocation(id_, name), x, y, z, w);
}
void ShaderProgram::set(const char* name, bool value) const {
  glUniform1i(glGetUniformLocation(id_, name), value ? 1 : 0);
}

}  // namespace sk::render
