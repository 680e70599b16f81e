#pragma once
// The standard benchmark fields of DESIGN.md: float32, x fastest, sample i of N at lo + (hi - lo) i/(N-1).

#include "ScalarField.h"

#include <string>

namespace strata::bench {

// "sphere256", "gyroid256" or "cascades"; built once and cached.
const ScalarField& standardField(const std::string& name);

} // namespace strata::bench
