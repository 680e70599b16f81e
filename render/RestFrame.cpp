#include "RestFrame.h"

#include "MaterialRenderer.h"
#include "SteppedScene.h"
#include "TerrainRenderer.h"

#include <epoxy/gl.h>

#include <algorithm>

namespace strata::render {

using Clock = std::chrono::steady_clock;

void RestFrame::start(TerrainRenderer& renderer, const PreviewFrame& frame, const ColourSettings& colour)
{
    cancel();
    renderer.beginScene(frame, kTrianglesPerStep);
    started(renderer, {frame.width, frame.height}, colour);
}

void RestFrame::start(MaterialRenderer& renderer, const MaterialFrame& frame, const ColourSettings& colour)
{
    cancel();
    renderer.beginScene(frame, kPixelsPerStep);
    started(renderer, {frame.width, frame.height}, colour);
}

void RestFrame::started(SteppedScene& scene, glm::ivec2 size, const ColourSettings& colour)
{
    dropFence();
    scene_ = &scene;
    colour_ = colour;
    size_ = size;
    allocate(size_);
    costMs_ = longestIssueMs_ = 0.0;
    steps_ = 0;
    presentedBands_ = 0;
    state_ = State::Drawing;
}

bool RestFrame::lastStepDone()
{
    if (!fence_) return true;
    const GLenum r = glClientWaitSync(static_cast<GLsync>(fence_), 0, 0);
    if (r == GL_TIMEOUT_EXPIRED) return false;
    // Signalled (or a failed wait: nothing to wait for then either).
    glDeleteSync(static_cast<GLsync>(fence_));
    fence_ = nullptr;
    costMs_ += std::chrono::duration<double, std::milli>(Clock::now() - issuedAt_).count();
    return true;
}

void RestFrame::issued(Clock::time_point began)
{
    // Rasterising starts now, on llvmpipe's threads; the fence says when it is over.
    glFlush();
    longestIssueMs_ = std::max(longestIssueMs_, std::chrono::duration<double, std::milli>(Clock::now() - began).count());
    ++steps_;
    fence_ = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
    if (!fence_) glFinish(); // no fence (a driver error): the step is waited for here instead
    issuedAt_ = began;
}

bool RestFrame::advance()
{
    if (state_ == State::Complete) return true;
    if (state_ == State::Idle || !lastStepDone()) return false;
    if (state_ == State::Presenting && presentedBands_ == kPresentBands) {
        state_ = State::Complete;
        return true;
    }
    const Clock::time_point began = Clock::now();
    if (state_ == State::Drawing && !scene_->renderStep()) state_ = State::Presenting;
    if (state_ == State::Presenting) {
        // The scene is resolved: the view transform into the frame's own target (the window shows the
        // last frame until presentTo()), a band of rows a step as the resolve.
        const int y0 = size_.y * presentedBands_ / kPresentBands, y1 = size_.y * (presentedBands_ + 1) / kPresentBands;
        glEnable(GL_SCISSOR_TEST);
        glScissor(0, y0, size_.x, y1 - y0);
        scene_->presentScene(framebuffer_, colour_);
        glDisable(GL_SCISSOR_TEST);
        ++presentedBands_;
    }
    issued(began);
    return false;
}

void RestFrame::cancel()
{
    // GL-free, so that it can be called without the context: the last step's fence stays for the next
    // start() or release() to delete (its work goes on; nothing will wait for it).
    state_ = State::Idle;
}

void RestFrame::dropFence()
{
    if (!fence_) return;
    glDeleteSync(static_cast<GLsync>(fence_));
    fence_ = nullptr;
}

void RestFrame::presentTo(unsigned framebuffer)
{
    if (state_ != State::Complete) return;
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
    glBlitFramebuffer(0, 0, size_.x, size_.y, 0, 0, size_.x, size_.y, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
}

void RestFrame::allocate(glm::ivec2 size)
{
    if (framebuffer_ && allocated_ == size) return;
    release();
    glGenTextures(1, &texture_);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA8, size.x, size.y);
    glBindTexture(GL_TEXTURE_2D, 0);
    glGenFramebuffers(1, &framebuffer_);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_, 0);
    allocated_ = size;
}

void RestFrame::release()
{
    cancel();
    dropFence();
    if (framebuffer_) glDeleteFramebuffers(1, &framebuffer_);
    if (texture_) glDeleteTextures(1, &texture_);
    framebuffer_ = texture_ = 0;
    allocated_ = {0, 0};
}

} // namespace strata::render
