#pragma once
// The standard benchmark fields of DESIGN.md: float32, x fastest, sample i of N at lo + (hi - lo) i/(N-1).
// Plain C++17 so the VTK peer benchmark (which cannot be C++20) includes it too.

#include <cstddef>
#include <string>

namespace strata {
struct ScalarField;
}

namespace strata::bench {

// "sphere256", "gyroid256" or "cascades"; built once and cached.
const ScalarField& standardField(const std::string& name);

struct RawField {
    const float* values;
    size_t count;
    int points[3];
    float origin[3];
    float spacing[3];
};
RawField rawStandardField(const std::string& name);

} // namespace strata::bench
