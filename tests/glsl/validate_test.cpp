// glslang as the project uses it: plain GLSL 450 core passes (no GL-SPIR-V rules), an error
// comes back with its line, and both glslang's and the drivers' logs are read for line numbers.
#include <gtest/gtest.h>

#include "shader_path/gl_program.h"
#include "shader_path/glsl_validate.h"

namespace isotrace::glsl {
namespace {

TEST(GlslValidate, PlainUniformsPassAsOrdinaryGlsl) {
  // Under GLSLANG_CLIENT_OPENGL this fails: "non-opaque uniform variables need a layout".
  const Validation v = validate(
      "#version 450 core\nuniform vec3 eye;\nout vec4 c;\nvoid main() { c = vec4(eye, 1.0); }\n",
      Stage::fragment);
  EXPECT_TRUE(v.ok) << v.log;
  EXPECT_TRUE(v.errors.empty());
}

TEST(GlslValidate, AnErrorComesBackWithItsLine) {
  const Validation v =
      validate("#version 450 core\nout vec4 c;\nvoid main() {\n  c = vec4(nowhere, 1.0);\n}\n",
               Stage::fragment);
  ASSERT_FALSE(v.ok);
  ASSERT_FALSE(v.errors.empty()) << v.log;
  EXPECT_EQ(v.errors[0].line, 4);
  EXPECT_NE(v.errors[0].message.find("nowhere"), std::string::npos) << v.errors[0].message;
}

TEST(GlslValidate, LinkingFindsAFunctionDeclaredButNeverDefined) {
  const Validation v = validate(
      "#version 450 core\nlayout(local_size_x = 1) in;\nfloat f(float x);\n"
      "void main() { float y = f(1.0); }\n",
      Stage::compute);
  EXPECT_FALSE(v.ok) << v.log;
  EXPECT_FALSE(v.errors.empty());
}

TEST(GlslValidate, GlslangLogLinesAreReadWithLineAndMessage) {
  const auto d = parse_glslang_log(
      "ERROR: 0:12: 'foo' : undeclared identifier \nERROR: 0:13: '' : compilation terminated \n"
      "ERROR: 2 compilation errors.  No code generated.\n\n");
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].line, 12);
  EXPECT_EQ(d[0].message, "'foo' : undeclared identifier");
  EXPECT_EQ(d[1].line, 13);
}

TEST(GlslValidate, MesaAndNvidiaDriverLogsAreReadForTheLine) {
  const auto mesa = parse_driver_log("0:57(12): error: `v9' undeclared\n");
  ASSERT_EQ(mesa.size(), 1u);
  EXPECT_EQ(mesa[0].line, 57);
  EXPECT_EQ(mesa[0].message, "error: `v9' undeclared");
  const auto nvidia = parse_driver_log("0(57) : error C1008: undefined variable \"v9\"\n");
  ASSERT_EQ(nvidia.size(), 1u);
  EXPECT_EQ(nvidia[0].line, 57);
  EXPECT_TRUE(parse_driver_log("0:3(1): warning: unused\n").empty());
}

}  // namespace
}  // namespace isotrace::glsl
