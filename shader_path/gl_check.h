// Every GL call goes through ISOTRACE_GL, which reads glGetError right after it and throws an
// isotrace::Error naming the call, its file:line and the GL error. A GL error left unread would
// surface much later against an innocent call, so no call escapes the check.
#pragma once

#include <glad/gl.h>

#include <string>
#include <type_traits>
#include <vector>

namespace isotrace::gl {

// Throws isotrace::Error when glGetError reports anything (every pending error is drained).
void check_error(const char* call, const char* file, int line);

// "GL_INVALID_OPERATION" for 0x0502, and so on.
std::string error_name(GLenum error);

template <class F>
auto checked(F&& call, const char* text, const char* file, int line) {
  if constexpr (std::is_void_v<decltype(call())>) {
    call();
    check_error(text, file, line);
  } else {
    auto result = call();
    check_error(text, file, line);
    return result;
  }
}

// The info logs of a shader and of a program (empty when the driver wrote none).
std::string shader_log(GLuint shader);
std::string program_log(GLuint program);

// Compiles one shader stage from `text`: the shader, or 0 when the driver refused it, with its
// log in `log` (the failed shader is deleted). GL errors throw, as every checked call does.
GLuint compile_shader(GLenum type, const char* text, std::string& log);

// Links compiled shader stages into a program: the program, or 0 when the driver refused to
// link, with its log in `log` (the failed program is deleted). The shaders are deleted in every
// outcome, a GL error's throw included: a linked program keeps its code.
GLuint link_program(const std::vector<GLuint>& shaders, std::string& log);

// The byte offset the driver reports for uniform `name` in its block (GL_UNIFORM_OFFSET), or -1
// where it reports none (no such member, or inactive).
GLint uniform_offset(GLuint program, const char* name);

// A 2D texture of one level, `format` storage, filtered by `filter` both ways (GL_NEAREST for
// targets nothing samples and for pictures shown pixel for pixel, GL_LINEAR for scaled ones).
GLuint create_texture_2d(GLenum format, int width, int height, GLenum filter);

}  // namespace isotrace::gl

// Works for calls with and without a result: `GLuint q = ISOTRACE_GL(glCreateShader(t));`.
#define ISOTRACE_GL(call) ::isotrace::gl::checked([&] { return call; }, #call, __FILE__, __LINE__)
