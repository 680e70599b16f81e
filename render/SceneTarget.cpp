#include "SceneTarget.h"

#include "GlDriver.h"

#include <epoxy/gl.h>

namespace strata::render {

Status SceneTarget::initialize()
{
    glGenVertexArrays(1, &emptyVao_);
    if (Status built = displayProgram_.build("fullscreen.vert", "display.frag"); !built) return built;
    // Built now, not inside the first reduced frame, whose cost the frame budget measures; a failure is
    // reported with the renderer's and reduced frames show magenta.
    std::string failed;
    if (Status built = upscaleProgram_.build("fullscreen.vert", "upscale.frag"); !built) failed = built.message();
    // Without it, filtered frames are resolved as they are (aliased) and the failure says why.
    if (Status built = edgeFilterProgram_.build("fullscreen.vert", "edge_filter.frag"); !built)
        failed += (failed.empty() ? "" : "\n") + built.message();
    softwareRasteriser_ = isSoftwareRenderer(glRendererName());
    if (!failed.empty()) return fail(failed);
    return {};
}

Antialiasing SceneTarget::resolved(Antialiasing antialiasing) const
{
    return resolveAntialiasing(antialiasing, softwareRasteriser_);
}

void SceneTarget::begin(glm::ivec2 size, Antialiasing antialiasing)
{
    antialiasing = resolved(antialiasing);
    // Full and reduced frames alternate (moving, then at rest): each keeps its own targets, so that a
    // switch allocates nothing (fresh pages cost ~10 us per 4 KiB on llvmpipe's VM, ~0.1 s a full target).
    switch (antialiasing) {
    case Antialiasing::Multisample: current_ = 0; break;
    case Antialiasing::EdgeFilter: current_ = 1; break;
    default: current_ = 2; break; // None (Auto is resolved above)
    }
    Targets& t = targets_[current_];
    if (size != t.size || !t.framebuffer) allocate(t, size, antialiasing);
    glBindFramebuffer(GL_FRAMEBUFFER, t.msFramebuffer);
    glViewport(0, 0, size.x, size.y);
    glDisable(GL_BLEND);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_POLYGON_OFFSET_FILL); // a shadow map's pass dropped part-way leaves it on
    glDepthMask(GL_TRUE);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

void SceneTarget::resume()
{
    const Targets& t = targets_[current_];
    glBindFramebuffer(GL_FRAMEBUFFER, t.msFramebuffer);
    glViewport(0, 0, t.size.x, t.size.y);
    glDisable(GL_BLEND);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDepthMask(GL_TRUE);
}

void SceneTarget::allocate(Targets& t, glm::ivec2 size, Antialiasing antialiasing)
{
    releaseTargets(t);
    t.size = size;
    const int samples = antialiasing == Antialiasing::Multisample ? kMultisampleSamples : 0; // 0: no multisampling
    glGenFramebuffers(1, &t.msFramebuffer);
    glBindFramebuffer(GL_FRAMEBUFFER, t.msFramebuffer);
    if (antialiasing == Antialiasing::EdgeFilter) {
        glGenTextures(1, &t.filteredColour);
        glBindTexture(GL_TEXTURE_2D, t.filteredColour);
        glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA16F, size.x, size.y);
        // Linear: the filter blends a pixel with its neighbour by one fetch between them.
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t.filteredColour, 0);
    } else {
        glGenRenderbuffers(1, &t.msColour);
        glBindRenderbuffer(GL_RENDERBUFFER, t.msColour);
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA16F, size.x, size.y);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, t.msColour);
    }
    glGenRenderbuffers(1, &t.msDepth);
    glBindRenderbuffer(GL_RENDERBUFFER, t.msDepth);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, size.x, size.y);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, t.msDepth);

    glGenTextures(1, &t.texture);
    glBindTexture(GL_TEXTURE_2D, t.texture);
    glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA16F, size.x, size.y);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glGenFramebuffers(1, &t.framebuffer);
    glBindFramebuffer(GL_FRAMEBUFFER, t.framebuffer);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t.texture, 0);
}

void SceneTarget::resolve()
{
    const Targets& t = targets_[current_];
    if (t.filteredColour && edgeFilterProgram_.valid()) {
        glBindFramebuffer(GL_FRAMEBUFFER, t.framebuffer);
        glViewport(0, 0, t.size.x, t.size.y);
        glDisable(GL_DEPTH_TEST);
        glDisable(GL_BLEND);
        glUseProgram(edgeFilterProgram_.id());
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, t.filteredColour);
        glUniform1i(edgeFilterProgram_.uniform("u_scene"), 0);
        glBindVertexArray(emptyVao_);
        glDrawArrays(GL_TRIANGLES, 0, 3);
        glBindVertexArray(0);
        glUseProgram(0);
        return;
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, t.msFramebuffer);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, t.framebuffer);
    glBlitFramebuffer(0, 0, t.size.x, t.size.y, 0, 0, t.size.x, t.size.y, GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

void SceneTarget::resolveBand(int band, int bands)
{
    if (bands <= 1) {
        resolve();
        return;
    }
    const glm::ivec2 size = targets_[current_].size;
    const int y0 = size.y * band / bands, y1 = size.y * (band + 1) / bands;
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, y0, size.x, y1 - y0);
    resolve();
    glDisable(GL_SCISSOR_TEST);
}

void SceneTarget::bindResolved()
{
    const Targets& t = targets_[current_];
    glBindFramebuffer(GL_FRAMEBUFFER, t.framebuffer);
    glViewport(0, 0, t.size.x, t.size.y);
}

void SceneTarget::setColourConfig(std::shared_ptr<const ColourConfig> config)
{
    colourConfig_ = std::move(config);
    ocioPass_.release();
}

void SceneTarget::present(unsigned framebuffer, const ColourSettings& colour, bool raw, glm::ivec2 display)
{
    const glm::ivec2 size = targets_[current_].size;
    if (display.x <= 0 || display.y <= 0 || display == size || !targets_[current_].texture) {
        transform(framebuffer, colour, raw);
        return;
    }
    if (displaySize_ != size || !displayFramebuffer_) {
        if (displayFramebuffer_) glDeleteFramebuffers(1, &displayFramebuffer_);
        if (displayTexture_) glDeleteTextures(1, &displayTexture_);
        displaySize_ = size;
        glGenTextures(1, &displayTexture_);
        glBindTexture(GL_TEXTURE_2D, displayTexture_);
        glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA8, size.x, size.y);
        // Linear: upscale.frag's bicubic filter is made of bilinear fetches.
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        glGenFramebuffers(1, &displayFramebuffer_);
        glBindFramebuffer(GL_FRAMEBUFFER, displayFramebuffer_);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, displayTexture_, 0);
    }
    transform(displayFramebuffer_, colour, raw);
    upscale(framebuffer, display);
}

void SceneTarget::upscale(unsigned framebuffer, glm::ivec2 display)
{
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glViewport(0, 0, display.x, display.y);
    if (!upscaleProgram_.valid()) {
        // A visible failure, never a black image: magenta (error() says why).
        glClearColor(0.8f, 0.0f, 0.8f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        return;
    }
    glUseProgram(upscaleProgram_.id());
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, displayTexture_);
    glUniform1i(upscaleProgram_.uniform("u_image"), 0);
    glBindVertexArray(emptyVao_);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glUseProgram(0);
}

void SceneTarget::transform(unsigned framebuffer, const ColourSettings& colour, bool raw)
{
    if (colourConfig_) {
        const std::string display = colour.display.toStdString(), view = colour.view.toStdString();
        const std::string key = colourConfig_->source() + "|" + display + "|" + view;
        if (ocioPass_.key() != key && colourKeyFailed_ != key) {
            colourStatus_ = {};
            colourKeyFailed_.clear();
            if (Status built = ocioPass_.build(*colourConfig_, display, view); !built) {
                colourStatus_ = fail(built.message() + " [" + key + "]; showing the built-in sRGB curve instead");
                colourKeyFailed_ = key;
            }
        }
    }
    const Targets& t = targets_[current_];
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glViewport(0, 0, t.size.x, t.size.y);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    // The scissor is the caller's: RestFrame presents in bands of rows (every renderer's scene leaves it
    // off). Turned off here, each band was the whole pass again.
    if (!displayProgram_.valid() || !t.texture) {
        // A visible failure, never a black image: magenta.
        glClearColor(0.8f, 0.0f, 0.8f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        return;
    }
    if (ocioPass_.valid()) {
        ocioPass_.draw(t.texture, colour.exposure, raw, emptyVao_);
        return;
    }
    glUseProgram(displayProgram_.id());
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, t.texture);
    glUniform1i(displayProgram_.uniform("u_scene"), 0);
    glUniform1f(displayProgram_.uniform("u_exposure"), colour.exposure);
    glUniform1i(displayProgram_.uniform("u_raw"), raw ? 1 : 0);
    glBindVertexArray(emptyVao_);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glUseProgram(0);
}

void SceneTarget::read(uint16_t* rgbaHalf)
{
    const Targets& t = targets_[current_];
    glBindFramebuffer(GL_READ_FRAMEBUFFER, t.framebuffer);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, t.size.x, t.size.y, GL_RGBA, GL_HALF_FLOAT, rgbaHalf);
}

void SceneTarget::releaseTargets(Targets& t)
{
    if (t.msFramebuffer) glDeleteFramebuffers(1, &t.msFramebuffer);
    if (t.framebuffer) glDeleteFramebuffers(1, &t.framebuffer);
    if (t.msColour) glDeleteRenderbuffers(1, &t.msColour);
    if (t.msDepth) glDeleteRenderbuffers(1, &t.msDepth);
    if (t.filteredColour) glDeleteTextures(1, &t.filteredColour);
    if (t.texture) glDeleteTextures(1, &t.texture);
    t = {};
}

void SceneTarget::releaseTargets()
{
    for (Targets& t : targets_) releaseTargets(t);
    if (displayFramebuffer_) glDeleteFramebuffers(1, &displayFramebuffer_);
    if (displayTexture_) glDeleteTextures(1, &displayTexture_);
    displayFramebuffer_ = displayTexture_ = 0;
    displaySize_ = {0, 0};
    current_ = 0;
}

void SceneTarget::release()
{
    displayProgram_.release();
    upscaleProgram_.release();
    edgeFilterProgram_.release();
    ocioPass_.release();
    releaseTargets();
    if (emptyVao_) glDeleteVertexArrays(1, &emptyVao_);
    emptyVao_ = 0;
}

} // namespace strata::render
