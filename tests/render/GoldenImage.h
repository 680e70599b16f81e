#pragma once
// Golden-image comparison for render tests, after f3d's TestSDKHelpers: a missing golden is written from
// the output and the test fails (look at it, then commit it on purpose); a failing comparison saves the
// output beside the golden as NAME.actual.png and reports both sizes and the error numbers.

#include "RenderedImage.h"

#include <string>

namespace strata::test {

struct GoldenTolerance {
    // A channel differing by more than this (0..1 display-referred) is a failing sample...
    double failThreshold;
    // ...and the comparison fails when more than this fraction of samples fail.
    double failFraction;
};

// Empty on a match, otherwise the reason. Goldens live in tests/goldens/NAME.png (8-bit display values).
std::string compareWithGolden(const render::RenderedImage& image, const std::string& name,
                              const GoldenTolerance& tolerance);

} // namespace strata::test
