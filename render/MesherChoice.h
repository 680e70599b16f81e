#pragma once
// Which mesher makes the terrain: the GPU's compute marching cubes or the CPU's. "auto" takes the GPU on
// hardware drivers and the CPU on software ones (llvmpipe), where the CPU mesher is several times faster
// (docs/benchmarks.md); an explicit choice is honoured, and the GPU falls back to the CPU when compute is
// unavailable. The reason is for the status bar and the command line.

#include <string>

namespace strata::render {

enum class MesherKind { Gpu, Cpu };

struct MesherChoice {
    MesherKind kind = MesherKind::Cpu;
    std::string reason;
};

// `requested`: "auto", "gpu" or "cpu" (empty: $STRATA_MESHER, else auto). `gpuError`: why the GPU mesher
// cannot run, empty when it can; `glRenderer`: GL_RENDERER.
MesherChoice chooseMesher(std::string requested, const std::string& gpuError, const std::string& glRenderer);

// Whether `name` is one of auto, gpu, cpu.
bool isMesherName(const std::string& name);

} // namespace strata::render
