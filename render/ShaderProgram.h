#pragma once
// A GLSL program built from the embedded shader files (:/shaders/NAME), with #include "name" resolved,
// and compile or link failures reported with the file, the line and the driver's log.

#include <epoxy/gl.h>

#include <string>
#include <vector>

namespace strata::render {

struct ShaderSource {
    std::string text;               // with includes expanded and #line directives
    std::vector<std::string> files; // #line source-string numbers -> file names
};

// Reads :/shaders/NAME and expands includes (each file once per program). Throws nothing: a missing
// file leaves `error` set.
ShaderSource loadShaderSource(const std::string& name, std::string& error);

// Rewrites a driver log's "0:12(5)" (Mesa) or "0(12)" (NVIDIA) locations as "file.glsl:12".
std::string annotateShaderLog(const std::string& log, const std::vector<std::string>& files);

class ShaderProgram {
public:
    ShaderProgram() = default;
    ~ShaderProgram(); // needs the context that built it current
    ShaderProgram(const ShaderProgram&) = delete;
    ShaderProgram& operator=(const ShaderProgram&) = delete;

    // Builds from a vertex and a fragment shader name; false with error() set on failure.
    bool build(const std::string& vertexName, const std::string& fragmentName);
    // The same with a fragment source made at run time (named for messages), e.g. with OCIO's GLSL.
    bool build(const std::string& vertexName, const ShaderSource& fragment, const std::string& fragmentName);
    // Builds a compute program; `defines` (lines of #define) go right after #version.
    bool buildCompute(const std::string& computeName, const std::string& defines = {});
    void release();

    GLuint id() const { return program_; }
    bool valid() const { return program_ != 0; }
    const std::string& error() const { return error_; }
    GLint uniform(const char* name) const { return glGetUniformLocation(program_, name); }

private:
    GLuint program_ = 0;
    std::string error_;
};

} // namespace strata::render
