// Shader sources as render builds them, without a GL context: includes, #line mapping, log annotation.

#include "ShaderProgram.h"

#include <gtest/gtest.h>

namespace strata::render {
namespace {

TEST(ShaderSource, IncludesExpandOnceWithLineDirectives)
{
    std::string error;
    const ShaderSource src = loadShaderSource("display.frag", error);
    ASSERT_TRUE(error.empty()) << error;
    ASSERT_EQ(src.files.size(), 2u);
    EXPECT_EQ(src.files[0], "display.frag");
    EXPECT_EQ(src.files[1], "colour.glsl");
    EXPECT_EQ(src.text.rfind("#version 430 core\n", 0), 0u) << "#version stays first";
    EXPECT_NE(src.text.find("#line 1 1\n"), std::string::npos) << "the include starts at its line 1";
    EXPECT_NE(src.text.find("vec3 linearToSrgb(vec3 c)"), std::string::npos);
    EXPECT_EQ(src.text.find("#include"), std::string::npos);
}

TEST(ShaderSource, TheDensityFunctionIsEmbeddedForTheGpu)
{
    std::string error;
    const ShaderSource src = loadShaderSource("density.glsl", error);
    ASSERT_TRUE(error.empty()) << error;
    EXPECT_NE(src.text.find("float strata_density(vec3 p)"), std::string::npos);
}

TEST(ShaderSource, MissingShadersAreNamed)
{
    std::string error;
    loadShaderSource("nope.frag", error);
    EXPECT_NE(error.find("nope.frag"), std::string::npos) << error;
}

TEST(ShaderSource, DriverLogsPointAtFileAndLine)
{
    const std::vector<std::string> files = {"mesh_preview.frag", "colour.glsl"};
    // Mesa
    EXPECT_EQ(annotateShaderLog("1:4(12): error: syntax error\n", files),
              "colour.glsl:4(12): error: syntax error\n");
    // NVIDIA
    EXPECT_EQ(annotateShaderLog("0(27) : error C1008: undefined variable\n", files),
              "mesh_preview.frag:27 : error C1008: undefined variable\n");
    // Numbers that are not locations stay as they are.
    EXPECT_EQ(annotateShaderLog("error: 3 arguments, expected 2\n", files),
              "error: 3 arguments, expected 2\n");
}

} // namespace
} // namespace strata::render
