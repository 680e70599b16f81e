#pragma once
// The viewport's frame budget, GL-free: cheap frames while something moves, the full frame at rest
// (Blender's "resolution scale during navigation"). The caller says whether something moves and reports
// what each frame cost with the GPU idle at its end; the budget picks the next frame's quality from
// those costs. Full-quality frames that already fit the budget are never reduced, so a fast GPU always
// draws full frames. The steps, as far as needed: no antialiasing and at most kFastLayerCap parallax layers, a
// scale down to kMinScale, then the coarse mesh (for good, until a full frame fits the budget again).

#include "FrameQuality.h"

#include <string>

namespace strata::render {

enum class FrameQualityPreference { Auto, AlwaysFull, AlwaysFast };

const char* preferenceName(FrameQualityPreference p); // "auto", "full", "fast"
bool preferenceFromName(const std::string& name, FrameQualityPreference& out);

class FrameBudget {
public:
    static constexpr double kDefaultBudgetMs = 100.0;
    static constexpr double kMinBudgetMs = 10.0;
    static constexpr double kMaxBudgetMs = 2000.0;
    // Time without a change after which the full frame follows, in milliseconds.
    static constexpr int kRestMs = 200;
    // Fast frames go no lower: a quarter of the display's pixels a side stays legible once upscaled.
    static constexpr float kMinScale = 0.25f;
    // Fast frames march at most this many parallax layers: the relief stays, its steps show a little.
    static constexpr int kFastLayerCap = 8;

    // Clamped to [kMinBudgetMs, kMaxBudgetMs].
    void setBudgetMs(double ms);
    double budgetMs() const { return budgetMs_; }
    void setPreference(FrameQualityPreference p) { preference_ = p; }
    FrameQualityPreference preference() const { return preference_; }

    // The quality of the next frame; `moving`: the camera, the sun, a drag or an edit changed it within
    // the rest time.
    FrameQuality next(bool moving) const;
    // What a frame drawn at `drawn` cost, in milliseconds, the GPU idle at its end.
    void record(const FrameQuality& drawn, double ms);
    // The last full frame's cost; negative before the first.
    double fullFrameMs() const { return fullMs_; }
    // The frame a moving view would draw were full frames over the budget (its current guess).
    FrameQuality fastFrame() const { return fast(fastScale_); }

private:
    // Without the sun's shadow: its taps put the navigation frame over budget on llvmpipe (issue 18).
    FrameQuality fast(float scale) const { return {scale, Antialiasing::None, kFastLayerCap, coarse_, false}; }

    double budgetMs_ = kDefaultBudgetMs;
    FrameQualityPreference preference_ = FrameQualityPreference::Auto;
    double fullMs_ = -1.0;
    bool fastMeasured_ = false; // a fast frame has been drawn: its cost, not a guess, sets the scale
    float fastScale_ = 0.5f; // adapted from each fast frame's cost
    bool coarse_ = false;    // the smallest scale alone was over the budget
};

} // namespace strata::render
