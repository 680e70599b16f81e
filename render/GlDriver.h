#pragma once
// Facts about the current context's driver that choose between code paths (anisotropic filtering, the
// terrain mesher, long occlusion rays).

#include <epoxy/gl.h>

#include <string>

namespace strata::render {

// GL_RENDERER of the current context, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
inline std::string glRendererName()
{
    const auto* name = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    return name ? name : "";
}

// Mesa's software rasterisers, where compute and texture filtering run on the CPU.
inline bool isSoftwareRenderer(const std::string& renderer)
{
    return renderer.find("llvmpipe") != std::string::npos || renderer.find("softpipe") != std::string::npos;
}

} // namespace strata::render
