#pragma once
// A display-referred framebuffer of a given size for present(), with the GL context current: what
// offscreen renders read back and what benchmarks present into.

#include <epoxy/gl.h>

namespace strata::render {

struct DisplayTarget {
    GLuint framebuffer = 0, texture = 0;
    // RGBA16 for exports (16-bit files stay exact); RGBA8 stands in for a window's framebuffer.
    DisplayTarget(int w, int h, GLenum format = GL_RGBA16)
    {
        glGenTextures(1, &texture);
        glBindTexture(GL_TEXTURE_2D, texture);
        glTexStorage2D(GL_TEXTURE_2D, 1, format, w, h);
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

} // namespace strata::render
