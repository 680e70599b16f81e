#pragma once
// CPU evaluation of the density function: shaders/density.glsl compiled as C++ (the very same source the
// GPU runs), over the project's noise volumes.

#include "DensityUniforms.h"
#include "NoiseVolumes.h"

#include <memory>

namespace strata {

class DensityKernel {
public:
    DensityKernel(const DensitySettings& settings);
    DensityKernel(const DensityUniforms& uniforms, std::shared_ptr<const NoiseVolumes> noise);
    ~DensityKernel();
    DensityKernel(const DensityKernel&);
    DensityKernel& operator=(const DensityKernel&);

    float operator()(glm::vec3 p) const;
    const DensityUniforms& uniforms() const;
    const NoiseVolumes& noise() const;
    // The same volumes, for an evaluator that outlives this kernel (DensitySimdKernel).
    std::shared_ptr<const NoiseVolumes> sharedNoise() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace strata
