#include "render/shader_program.hpp"

#include <stdexcept>
#include <string>

#include "render/gl.hpp"

namespace mm::render {

namespace {

std::string shader_log(GLuint shader) {
  GLint length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<size_t>(length > 0 ? length : 1), '\0');
  glGetShaderInfoLog(shader, length, nullptr, log.data());
  return log;
}

GLuint compile(const char* name, GLenum stage, const char* source, const std::string& defines) {
  // #version must stay the first line.
  const std::string text = source;
  const size_t eol = text.find('\n');
  const std::string full = eol == std::string::npos ? text : text.substr(0, eol + 1) + defines + text.substr(eol + 1);
  const char* full_source = full.c_str();
  const GLuint shader = glCreateShader(stage);
  glShaderSource(shader, 1, &full_source, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string log = shader_log(shader);
    glDeleteShader(shader);
    throw std::runtime_error(std::string("shader '") + name + (stage == GL_VERTEX_SHADER ? ".vert'" : ".frag'") +
                             " does not compile: " + log);
  }
  return shader;
}

}  // namespace

ShaderProgram::~ShaderProgram() {
  if (id_ != 0) glDeleteProgram(id_);
}

void ShaderProgram::build(const char* name, const char* vertex_source, const char* fragment_source,
                          const std::string& defines) {
  const GLuint vs = compile(name, GL_VERTEX_SHADER, vertex_source, defines);
  const GLuint fs = compile(name, GL_FRAGMENT_SHADER, fragment_source, defines);
  const GLuint program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);  // flagged; freed with the program
  glDeleteShader(fs);
  GLint ok = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<size_t>(length > 0 ? length : 1), '\0');
    glGetProgramInfoLog(program, length, nullptr, log.data());
    glDeleteProgram(program);
    throw std::runtime_error(std::string("shader program '") + name + "' does not link: " + log);
  }
  if (id_ != 0) glDeleteProgram(id_);
  id_ = program;
}

void ShaderProgram::use() const { glUseProgram(id_); }

int ShaderProgram::uniform(const char* name) const { return glGetUniformLocation(id_, name); }

}  // namespace mm::render
