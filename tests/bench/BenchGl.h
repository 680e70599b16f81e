#pragma once
// What the GPU benchmarks share: one headless context for the whole run, and an offscreen target of a
// given size for present().

#include "HeadlessGlContext.h"

#include <epoxy/gl.h>

#include <cstdio>
#include <cstdlib>

namespace strata::bench {

inline render::HeadlessGlContext& context()
{
    static render::HeadlessGlContext* gl = [] {
        unsetenv("DISPLAY");
        auto* c = new render::HeadlessGlContext;
        if (!c->create()) {
            std::fprintf(stderr, "GPU benchmarks: %s\n", c->error().c_str());
            std::exit(1);
        }
        std::fprintf(stderr, "GPU benchmarks on %s\n", c->description().c_str());
        return c;
    }();
    return *gl;
}

// An RGBA8 framebuffer standing in for the window's.
struct DisplayTarget {
    GLuint framebuffer = 0, texture = 0;
    DisplayTarget(int w, int h)
    {
        glGenTextures(1, &texture);
        glBindTexture(GL_TEXTURE_2D, texture);
        glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA8, w, h);
        glGenFramebuffers(1, &framebuffer);
        glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture, 0);
    }
    ~DisplayTarget()
    {
        glDeleteFramebuffers(1, &framebuffer);
        glDeleteTextures(1, &texture);
    }
    DisplayTarget(const DisplayTarget&) = delete;
    DisplayTarget& operator=(const DisplayTarget&) = delete;
};

} // namespace strata::bench
