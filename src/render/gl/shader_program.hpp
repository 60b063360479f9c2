#pragma once
// A linked GL program from two files of shaders/ and a variant. Needs a current context.

#include <memory>
#include <string>
#include <vector>

#include "render/gl/gl_api.hpp"

namespace mg::render {

class ShaderProgram {
 public:
  // Throws RuntimeFailure "shader grain.frag [TRIANGLE]: compile error: <GL info log>" (or
  // "link error") when the driver refuses it.
  ShaderProgram(const std::string& vertex_file, const std::string& fragment_file,
                const std::vector<std::string>& defines = {});
  // From complete source texts; `vertex_label` and `fragment_label` name them in errors.
  struct Sources {
    std::string vertex_label, vertex, fragment_label, fragment;
  };
  explicit ShaderProgram(const Sources& sources);
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  void use() const { glUseProgram(id_); }
  GLint uniform(const char* name) const { return glGetUniformLocation(id_, name); }
  GLuint id() const { return id_; }

 private:
  GLuint id_ = 0;
};

}  // namespace mg::render
