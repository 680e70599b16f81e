#include "SceneTarget.h"

namespace strata::render {

bool SceneTarget::initialize()
{
    error_.clear();
    glGenVertexArrays(1, &emptyVao_);
    if (!displayProgram_.build("fullscreen.vert", "display.frag")) {
        error_ = displayProgram_.error();
        return false;
    }
    // Built now, not inside the first reduced frame, whose cost the frame budget measures; a failure is
    // reported with the renderer's and reduced frames show magenta.
    if (!upscaleProgram_.build("fullscreen.vert", "upscale.frag")) error_ = upscaleProgram_.error();
    return true;
}

void SceneTarget::begin(glm::ivec2 size, int samples)
{
    samples = samples > 1 ? samples : 0; // 0: plain renderbuffers, no multisampling
    if (size != size_ || samples != samples_ || !framebuffer_) {
        releaseTargets();
        size_ = size;
        samples_ = samples;
        glGenRenderbuffers(1, &msColour_);
        glBindRenderbuffer(GL_RENDERBUFFER, msColour_);
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA16F, size.x, size.y);
        glGenRenderbuffers(1, &msDepth_);
        glBindRenderbuffer(GL_RENDERBUFFER, msDepth_);
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, size.x, size.y);
        glGenFramebuffers(1, &msFramebuffer_);
        glBindFramebuffer(GL_FRAMEBUFFER, msFramebuffer_);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msColour_);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, msDepth_);

        glGenTextures(1, &texture_);
        glBindTexture(GL_TEXTURE_2D, texture_);
        glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA16F, size.x, size.y);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glGenFramebuffers(1, &framebuffer_);
        glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_, 0);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, msFramebuffer_);
    glViewport(0, 0, size.x, size.y);
    glDisable(GL_BLEND);
    glDisable(GL_SCISSOR_TEST);
    glDepthMask(GL_TRUE);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

void SceneTarget::resolve()
{
    glBindFramebuffer(GL_READ_FRAMEBUFFER, msFramebuffer_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer_);
    glBlitFramebuffer(0, 0, size_.x, size_.y, 0, 0, size_.x, size_.y, GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

void SceneTarget::setColourConfig(std::shared_ptr<const ColourConfig> config)
{
    colourConfig_ = std::move(config);
    ocioPass_.release();
}

void SceneTarget::present(GLuint framebuffer, const ColourSettings& colour, bool raw, glm::ivec2 display)
{
    if (display.x <= 0 || display.y <= 0 || display == size_ || !texture_) {
        transform(framebuffer, colour, raw);
        return;
    }
    if (displaySize_ != size_ || !displayFramebuffer_) {
        if (displayFramebuffer_) glDeleteFramebuffers(1, &displayFramebuffer_);
        if (displayTexture_) glDeleteTextures(1, &displayTexture_);
        displaySize_ = size_;
        glGenTextures(1, &displayTexture_);
        glBindTexture(GL_TEXTURE_2D, displayTexture_);
        glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA8, size_.x, size_.y);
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

void SceneTarget::upscale(GLuint framebuffer, glm::ivec2 display)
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

void SceneTarget::transform(GLuint framebuffer, const ColourSettings& colour, bool raw)
{
    if (colourConfig_) {
        const std::string display = colour.display.toStdString(), view = colour.view.toStdString();
        const std::string key = colourConfig_->source() + "|" + display + "|" + view;
        if (ocioPass_.key() != key && colourError_.find(key) == std::string::npos) {
            colourError_.clear();
            if (!ocioPass_.build(*colourConfig_, display, view))
                colourError_ = ocioPass_.error() + " [" + key + "]; showing the built-in sRGB curve instead";
        }
    }
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glViewport(0, 0, size_.x, size_.y);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_SCISSOR_TEST);
    if (!displayProgram_.valid() || !texture_) {
        // A visible failure, never a black image: magenta.
        glClearColor(0.8f, 0.0f, 0.8f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        return;
    }
    if (ocioPass_.valid()) {
        ocioPass_.draw(texture_, colour.exposure, raw, emptyVao_);
        return;
    }
    glUseProgram(displayProgram_.id());
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, texture_);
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
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, size_.x, size_.y, GL_RGBA, GL_HALF_FLOAT, rgbaHalf);
}

void SceneTarget::releaseTargets()
{
    if (msFramebuffer_) glDeleteFramebuffers(1, &msFramebuffer_);
    if (framebuffer_) glDeleteFramebuffers(1, &framebuffer_);
    if (msColour_) glDeleteRenderbuffers(1, &msColour_);
    if (msDepth_) glDeleteRenderbuffers(1, &msDepth_);
    if (texture_) glDeleteTextures(1, &texture_);
    if (displayFramebuffer_) glDeleteFramebuffers(1, &displayFramebuffer_);
    if (displayTexture_) glDeleteTextures(1, &displayTexture_);
    msFramebuffer_ = framebuffer_ = msColour_ = msDepth_ = texture_ = 0;
    displayFramebuffer_ = displayTexture_ = 0;
    size_ = displaySize_ = {0, 0};
}

void SceneTarget::release()
{
    displayProgram_.release();
    upscaleProgram_.release();
    ocioPass_.release();
    releaseTargets();
    if (emptyVao_) glDeleteVertexArrays(1, &emptyVao_);
    emptyVao_ = 0;
}

} // namespace strata::render
