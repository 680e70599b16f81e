#pragma once
// Lets GLSL source written in the common GLSL/C++ subset compile as C++ (see shaders/density.glsl).
// Only the GLSL type names live in strata::glsl; the GLSL built-in functions are brought in by the one
// .cpp that includes GLSL function bodies (DensityKernel.cpp).

#include <glm/glm.hpp>

#include <cstddef>

namespace strata::glsl {
using vec2 = glm::vec2;
using vec3 = glm::vec3;
using vec4 = glm::vec4;
using ivec3 = glm::ivec3;
using ivec4 = glm::ivec4;
} // namespace strata::glsl
