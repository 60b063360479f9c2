#include "render/gl/shader_program.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "render/gl/shader_source.hpp"

namespace mg::render {
namespace {

std::string variant_name(const std::vector<std::string>& defines) {
  std::string s;
  for (const auto& d : defines) s += (s.empty() ? " [" : ", ") + d;
  return s.empty() ? s : s + "]";
}

std::string trimmed_log(std::string log) {
  while (!log.empty() && (log.back() == '\n' || log.back() == '\0' || log.back() == ' ')) log.pop_back();
  return log;
}

GLuint compile(GLenum type, const std::string& label, const std::string& src) {
  const GLuint shader = glCreateShader(type);
  const char* text = src.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint len = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &len);
    std::string log(static_cast<std::size_t>(std::max(len, 1)), '\0');
    glGetShaderInfoLog(shader, len, nullptr, log.data());
    glDeleteShader(shader);
    throw RuntimeFailure("shader " + label + ": compile error: " + trimmed_log(log));
  }
  return shader;
}

}  // namespace

ShaderProgram::ShaderProgram(const std::string& vertex_file, const std::string& fragment_file,
                             const std::vector<std::string>& defines)
    : ShaderProgram(Sources{vertex_file + variant_name(defines), shader_source(vertex_file, defines),
                            fragment_file + variant_name(defines), shader_source(fragment_file, defines)}) {}

ShaderProgram::ShaderProgram(const Sources& s) {
  const GLuint vs = compile(GL_VERTEX_SHADER, s.vertex_label, s.vertex);
  GLuint fs = 0;
  try {
    fs = compile(GL_FRAGMENT_SHADER, s.fragment_label, s.fragment);
  } catch (...) {
    glDeleteShader(vs);
    throw;
  }
  id_ = glCreateProgram();
  glAttachShader(id_, vs);
  glAttachShader(id_, fs);
  glLinkProgram(id_);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(id_, GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint len = 0;
    glGetProgramiv(id_, GL_INFO_LOG_LENGTH, &len);
    std::string log(static_cast<std::size_t>(std::max(len, 1)), '\0');
    glGetProgramInfoLog(id_, len, nullptr, log.data());
    glDeleteProgram(id_);
    throw RuntimeFailure("shader " + s.vertex_label + " + " + s.fragment_label + ": link error: " +
                         trimmed_log(log));
  }
}

ShaderProgram::~ShaderProgram() {
  if (id_) glDeleteProgram(id_);
}

}  // namespace mg::render
