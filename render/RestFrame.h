#pragma once
// The viewport's full-quality frame at rest, drawn without holding the GUI thread (issue 17). On llvmpipe
// the terrain's takes 0.6-1.4 s and the material view's 130-300 ms; drawn whole in paintGL they blocked
// input for all of it. Here the frame is issued in steps of bounded work (SteppedScene.h; the terrain: at
// most kTrianglesPerStep triangles of the shadow map's or the scene's pass, or one full-screen pass; the
// material view: at most kPixelsPerStep pixels of a pane), one step per call of advance(), into the
// renderer's own targets and then an offscreen display target: the window keeps showing the last frame
// until the whole frame is done, and presentTo() copies it in at once (never a half-drawn frame).
//
// Why steps, each fenced: llvmpipe bins a draw's triangles on the calling thread and rasterises after
// glFlush on its own threads, so a step blocks its caller only for its vertex work (~30 ms for
// kTrianglesPerStep of the default terrain); advance() issues the next step only once the last one's fence
// has signalled (polled, never waited on), because llvmpipe's rasteriser is shared by every context in the
// process: Qt composing the window waits behind whatever is queued, so no more than one step may be.
// Measured on this VM (docs/benchmarks.md, "The frame at rest off the GUI thread").
//
// GL-free header; every call with the renderer's context current.

#include "MaterialFrame.h"
#include "PreviewFrame.h"
#include "ProjectSettings.h"

#include <glm/vec2.hpp>

#include <chrono>
#include <cstddef>

namespace strata::render {

class MaterialRenderer;
class SteppedScene;
class TerrainRenderer;

class RestFrame {
public:
    // Triangles a step issues at most: ~30 ms of llvmpipe's vertex work on the 2-core VM, and a fourteenth
    // of the default terrain (~442 k triangles), so that each step's rasterising stays well inside the frame
    // budget as well.
    static constexpr size_t kTrianglesPerStep = 32768;
    // Pixels of a material pane a step shades at most: the frame of four panes costs ~0.1 us a pixel on
    // llvmpipe (the 2-core VM; the occlusion march with self-shadowing up to twice that), so a step is at
    // most ~40 ms of rasterising, what a window composition queued behind it would wait. Half of it took
    // the frame 340 ms to appear instead of 270, twice as much left a pane of a large window one step.
    static constexpr size_t kPixelsPerStep = 262144;

    RestFrame() = default;
    RestFrame(const RestFrame&) = delete;
    RestFrame& operator=(const RestFrame&) = delete;

    // Begins drawing `frame` with `renderer` (its width and height: the display's; full quality), to be
    // presented through `colour`; a frame in progress is dropped. The renderer must outlive the steps.
    void start(TerrainRenderer& renderer, const PreviewFrame& frame, const ColourSettings& colour);
    void start(MaterialRenderer& renderer, const MaterialFrame& frame, const ColourSettings& colour);
    // Issues the next step once the last one's GPU work is done (a poll, no wait); true once the whole frame
    // is done and presentTo() may show it.
    bool advance();
    bool inProgress() const { return state_ == State::Drawing || state_ == State::Presenting; }
    bool complete() const { return state_ == State::Complete; }
    // The frame is dropped: the renderer drew something else into its targets, or the view changed. No GL
    // call: the context need not be current.
    void cancel();
    // The complete frame into `framebuffer` (a GL name) at its origin, pixel for pixel.
    void presentTo(unsigned framebuffer);

    // What the frame cost, milliseconds: each step from its issue until its fence was seen signalled,
    // summed (the GPU time, as the frame budget counts a frame drawn whole).
    double costMs() const { return costMs_; }
    // The longest time one step held the calling thread (its issue), milliseconds.
    double longestIssueMs() const { return longestIssueMs_; }
    int steps() const { return steps_; }

    // Frees the GL objects; with the context current.
    void release();

private:
    enum class State { Idle, Drawing, Presenting, Complete };
    // True when the last step's work is done (or there is none).
    bool lastStepDone();
    void dropFence();
    void issued(std::chrono::steady_clock::time_point began);
    void allocate(glm::ivec2 size);
    // Begins the steps of `scene`, begun by its own beginScene().
    void started(SteppedScene& scene, glm::ivec2 size, const ColourSettings& colour);

    // The view transform's bands (rows), one a step: a full-screen pass rasterised at once would hold a
    // window composition queued behind it for all of it.
    static constexpr int kPresentBands = 4;

    SteppedScene* scene_ = nullptr; // the frame's renderer, while it is drawn
    State state_ = State::Idle;
    ColourSettings colour_;
    glm::ivec2 size_{0, 0};
    void* fence_ = nullptr; // the last step's GLsync
    std::chrono::steady_clock::time_point issuedAt_;
    double costMs_ = 0.0, longestIssueMs_ = 0.0;
    int steps_ = 0;
    int presentedBands_ = 0;
    // The display-referred frame (RGBA8, as the window's framebuffer), GL names.
    unsigned framebuffer_ = 0, texture_ = 0;
    glm::ivec2 allocated_{0, 0};
};

} // namespace strata::render
