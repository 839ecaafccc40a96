// A linked vertex + fragment program. Needs a current GL context for its
// whole life; errors (with the driver's log) are std::runtime_error.
#pragma once

#include <string>

namespace mm::render {

class ShaderProgram {
 public:
  ShaderProgram() = default;
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  // name: for messages only. defines (e.g. "#define SHAPE_KIND 2\n") go
  // into both stages right after their #version line.
  void build(const char* name, const char* vertex_source, const char* fragment_source, const std::string& defines = "");
  void use() const;
  // Location of a uniform; -1 (ignored by glUniform*) if the compiler
  // removed it.
  int uniform(const char* name) const;

 private:
  unsigned id_ = 0;
};

}  // namespace mm::render
