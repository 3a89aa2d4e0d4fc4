#include "shader_path/gl_check.h"

#include <cstdio>

#include "common/error.h"

namespace isotrace::gl {

std::string error_name(GLenum error) {
  switch (error) {
    case GL_INVALID_ENUM:
      return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE:
      return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION:
      return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION:
      return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY:
      return "GL_OUT_OF_MEMORY";
    case GL_STACK_UNDERFLOW:
      return "GL_STACK_UNDERFLOW";
    case GL_STACK_OVERFLOW:
      return "GL_STACK_OVERFLOW";
    default: {
      char text[32];
      std::snprintf(text, sizeof text, "GL error 0x%04x", unsigned(error));
      return text;
    }
  }
}

void check_error(const char* call, const char* file, int line) {
  GLenum first = glGetError();
  if (first == GL_NO_ERROR) return;
  // A context can hold several pending flags; clear them all so the next check starts clean.
  // The bound keeps a lost context (which may report errors forever) from hanging us.
  for (int i = 0; i < 16 && glGetError() != GL_NO_ERROR; ++i) {
  }
  throw Error(error_name(first) + " after " + call, SourceLocation{file, line, 0}, "gl");
}

std::string shader_log(GLuint shader) {
  GLint length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  if (length <= 1) return {};
  std::string log(size_t(length), '\0');
  glGetShaderInfoLog(shader, length, nullptr, log.data());
  log.resize(log.find('\0') == std::string::npos ? log.size() : log.find('\0'));
  return log;
}

GLuint compile_shader(GLenum type, const char* text, std::string& log) {
  const GLuint shader = ISOTRACE_GL(glCreateShader(type));
  ISOTRACE_GL(glShaderSource(shader, 1, &text, nullptr));
  ISOTRACE_GL(glCompileShader(shader));
  GLint ok = GL_FALSE;
  ISOTRACE_GL(glGetShaderiv(shader, GL_COMPILE_STATUS, &ok));
  if (ok == GL_TRUE) return shader;
  log = shader_log(shader);
  glDeleteShader(shader);
  return 0;
}

GLuint link_program(const std::vector<GLuint>& shaders, std::string& log) {
  GLuint program = 0;
  GLint ok = GL_FALSE;
  try {
    program = ISOTRACE_GL(glCreateProgram());
    for (GLuint s : shaders) ISOTRACE_GL(glAttachShader(program, s));
    ISOTRACE_GL(glLinkProgram(program));
    ISOTRACE_GL(glGetProgramiv(program, GL_LINK_STATUS, &ok));
    for (GLuint s : shaders) ISOTRACE_GL(glDetachShader(program, s));
  } catch (...) {
    for (GLuint s : shaders) glDeleteShader(s);
    if (program) glDeleteProgram(program);
    throw;
  }
  for (GLuint s : shaders) glDeleteShader(s);
  if (ok == GL_TRUE) return program;
  log = program_log(program);
  glDeleteProgram(program);
  return 0;
}

GLint uniform_offset(GLuint program, const char* name) {
  GLuint index = GL_INVALID_INDEX;
  ISOTRACE_GL(glGetUniformIndices(program, 1, &name, &index));
  if (index == GL_INVALID_INDEX) return -1;
  GLint offset = -1;
  ISOTRACE_GL(glGetActiveUniformsiv(program, 1, &index, GL_UNIFORM_OFFSET, &offset));
  return offset;
}

GLuint create_texture_2d(GLenum format, int width, int height, GLenum filter) {
  GLuint texture = 0;
  ISOTRACE_GL(glCreateTextures(GL_TEXTURE_2D, 1, &texture));
  ISOTRACE_GL(glTextureStorage2D(texture, 1, format, width, height));
  ISOTRACE_GL(glTextureParameteri(texture, GL_TEXTURE_MIN_FILTER, GLint(filter)));
  ISOTRACE_GL(glTextureParameteri(texture, GL_TEXTURE_MAG_FILTER, GLint(filter)));
  return texture;
}

std::string program_log(GLuint program) {
  GLint length = 0;
  glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
  if (length <= 1) return {};
  std::string log(size_t(length), '\0');
  glGetProgramInfoLog(program, length, nullptr, log.data());
  log.resize(log.find('\0') == std::string::npos ? log.size() : log.find('\0'));
  return log;
}

}  // namespace isotrace::gl
