// gl_check.h's helpers on this machine's EGL context (llvmpipe in CI): a program links, or
// comes back as 0 with the linker's log, and its shaders are gone either way; a member's offset
// is the driver's, -1 for a name the block does not hold.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "egl_context.h"
#include "shader_path/gl_check.h"

namespace isotrace::gl {
namespace {

using glsl_test::egl_context;

constexpr const char* kVertex = R"(#version 450 core
out vec2 uv;
void main() { uv = vec2(0.0); gl_Position = vec4(0.0, 0.0, 0.0, 1.0); }
)";
// Reads an input no vertex shader writes: it compiles alone and cannot link with kVertex.
constexpr const char* kUnmatchedFragment = R"(#version 450 core
layout(location = 3) in flat ivec4 never_written;
out vec4 colour;
void main() { colour = vec4(never_written); }
)";
constexpr const char* kCompute = R"(#version 450 core
layout(local_size_x = 1) in;
layout(std140, binding = 0) uniform Block { float a; vec3 b; int c; } block;
layout(std430, binding = 1) buffer Out { float o[]; };
void main() { o[0] = block.a + block.b.y + float(block.c); }
)";

GLuint compiled(GLenum type, const char* text) {
  std::string log;
  const GLuint shader = compile_shader(type, text, log);
  EXPECT_NE(shader, 0u) << log;
  return shader;
}

TEST(GlHelpers, AProgramLinksAndItsShadersAreDeleted) {
  std::string why;
  const std::unique_ptr<Context> context = egl_context(why);
  if (!context) GTEST_SKIP() << "no GL 4.5 context through EGL here: " << why;
  const GLuint shader = compiled(GL_COMPUTE_SHADER, kCompute);
  std::string log;
  const GLuint program = link_program({shader}, log);
  ASSERT_NE(program, 0u) << log;
  EXPECT_EQ(glIsShader(shader), GL_FALSE);
  // std140: a at 0, b at 16 (a vec3 aligns to 16), c right after b's 12 bytes, at 28.
  EXPECT_EQ(uniform_offset(program, "Block.a"), 0);
  EXPECT_EQ(uniform_offset(program, "Block.b"), 16);
  EXPECT_EQ(uniform_offset(program, "Block.c"), 28);
  EXPECT_EQ(uniform_offset(program, "Block.not_a_member"), -1);
  glDeleteProgram(program);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST(GlHelpers, AProgramThatDoesNotLinkIsZeroWithTheLinkersLog) {
  std::string why;
  const std::unique_ptr<Context> context = egl_context(why);
  if (!context) GTEST_SKIP() << "no GL 4.5 context through EGL here: " << why;
  const GLuint vertex = compiled(GL_VERTEX_SHADER, kVertex);
  const GLuint fragment = compiled(GL_FRAGMENT_SHADER, kUnmatchedFragment);
  std::string log;
  EXPECT_EQ(link_program({vertex, fragment}, log), 0u);
  EXPECT_FALSE(log.empty());
  EXPECT_EQ(glIsShader(vertex), GL_FALSE);
  EXPECT_EQ(glIsShader(fragment), GL_FALSE);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

}  // namespace
}  // namespace isotrace::gl
