#pragma once
// The density parameters as the density function reads them (shaders/density_uniforms.glsl, shared with
// the GPU), and their construction from the editable settings.

#include "DensitySettings.h"
#include "GlslPrelude.h"

namespace strata::glsl {
#include "density_uniforms.glsl"
} // namespace strata::glsl

namespace strata {

using DensityUniforms = glsl::DensityUniforms;

// std140: the arrays start on a 16-byte row and vec4s are tightly packed.
static_assert(offsetof(DensityUniforms, pillars) % 16 == 0);
static_assert(sizeof(glm::vec4) == 16);

// Packs the settings; pillars and octaves beyond the shader's capacity are the validator's business
// (ParamTable's list limits equal STRATA_MAX_PILLARS and STRATA_MAX_OCTAVES).
DensityUniforms makeDensityUniforms(const DensitySettings& s);

} // namespace strata
