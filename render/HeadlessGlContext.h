#pragma once
// A surfaceless EGL OpenGL 4.5 core context (Mesa's EGL_PLATFORM_SURFACELESS_MESA): rendering with no X
// server and no DISPLAY, for `strata render` and the render tests. Draw into a framebuffer object.

#include <string>

namespace strata::render {

class HeadlessGlContext {
public:
    HeadlessGlContext();
    ~HeadlessGlContext();
    HeadlessGlContext(const HeadlessGlContext&) = delete;
    HeadlessGlContext& operator=(const HeadlessGlContext&) = delete;

    // Creates the context and makes it current on this thread; false with error() set otherwise.
    bool create();
    const std::string& error() const { return error_; }
    // "OpenGL 4.5 (llvmpipe ...)", for messages.
    std::string description() const;

private:
    void* display_ = nullptr;
    void* context_ = nullptr;
    std::string error_;
};

} // namespace strata::render
