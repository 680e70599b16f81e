#include "MesherChoice.h"

#include <cstdlib>

namespace strata::render {

bool isMesherName(const std::string& name)
{
    return name == "auto" || name == "gpu" || name == "cpu";
}

MesherChoice chooseMesher(std::string requested, const std::string& gpuError, const std::string& glRenderer)
{
    if (requested.empty()) {
        const char* env = std::getenv("STRATA_MESHER");
        requested = env && isMesherName(env) ? env : "auto";
    }
    if (requested == "cpu") return {MesherKind::Cpu, "CPU mesher (as requested)"};
    if (!gpuError.empty()) return {MesherKind::Cpu, "CPU mesher: " + gpuError};
    if (requested == "gpu") return {MesherKind::Gpu, "GPU mesher (as requested)"};
    const bool software =
        glRenderer.find("llvmpipe") != std::string::npos || glRenderer.find("softpipe") != std::string::npos;
    if (software) return {MesherKind::Cpu, "CPU mesher: faster than compute on " + glRenderer};
    return {MesherKind::Gpu, "GPU mesher"};
}

} // namespace strata::render
