#pragma once
// The scene-linear HDR target every Strata renderer draws into (RGBA16F; 4x multisampled, or one sample
// a pixel with the edge filter, as FrameQuality's antialiasing says; resolved into a texture), and the
// view transform out of it: exposure, then the OCIO display/view, or a
// built-in filmic sRGB curve when there is no config (or it lacks the project's display/view;
// colourStatus() says why). A scene smaller than the display (the viewport's frame budget) goes through
// the view transform at its own size, then up to the display with a bicubic filter (upscale.frag).

#include "ColourConfig.h"
#include "FrameQuality.h"
#include "OcioDisplayPass.h"
#include "ProjectSettings.h"
#include "RenderStatus.h"
#include "ShaderProgram.h"

#include <glm/vec2.hpp>

#include <memory>
#include <string>

namespace strata::render {

class SceneTarget {
public:
    // With a context current. A failure names the shaders that did not build; the target still draws:
    // without the display shader present() shows magenta, without the upscale shader reduced frames do,
    // without the edge filter filtered frames are resolved as they are (aliased).
    Status initialize();
    // Binds the target at `size` for `antialiasing` (reallocated when the size changes), viewport set and
    // cleared.
    void begin(glm::ivec2 size, Antialiasing antialiasing = Antialiasing::Auto);
    // Binds the target begun last again, as begin() left it but not cleared: the next step of a scene drawn
    // in steps, after whatever was drawn between them.
    void resume();
    // Resolves the samples, or runs the edge filter, into the texture present() reads.
    void resolve();
    // The same for band `band` of `bands` bands of rows (bottom up), for a scene drawn in steps: the edge
    // filter reads the whole scene, so each band is what the whole pass writes there. One band: resolve().
    void resolveBand(int band, int bands);
    // Binds the resolved texture's framebuffer at the scene's size, for what is drawn over the scene after
    // the antialiasing (the material view's labels and rules).
    void bindResolved();
    // What Auto means on this context's driver; other choices as they are.
    Antialiasing resolved(Antialiasing antialiasing) const;
    void setColourConfig(std::shared_ptr<const ColourConfig> config);
    // The last scene into `framebuffer` at its origin; `raw` passes values through (debug views). Within
    // the caller's scissor when it has one enabled (drawn 1:1 only: the upscale ignores it).
    // `display`: the framebuffer's size when the scene was drawn smaller (upscaled to it); zero or the
    // scene's size: drawn 1:1.
    // `framebuffer`: a GL framebuffer name (GLuint).
    void present(unsigned framebuffer, const ColourSettings& colour, bool raw, glm::ivec2 display = {0, 0});
    // Failed when the config lacks the last present()'s display/view (or its transform did not build),
    // naming them: the built-in curve stood in.
    const Status& colourStatus() const { return colourStatus_; }
    // The last scene's scene-linear pixels, RGBA half floats, rows bottom-up.
    void read(uint16_t* rgbaHalf);
    void release();

    // The last begin()'s size.
    glm::ivec2 size() const { return targets_[current_].size; }
    // A vertex array with no attributes, for full-screen passes (a GL name).
    unsigned emptyVertexArray() const { return emptyVao_; }

private:
    struct Targets {
        // Drawn into: multisampled renderbuffers, or a one-sample colour texture (filteredColour, which
        // the edge filter samples) or renderbuffer.
        // GL names (GLuint), unsigned so that this header needs no GL.
        unsigned msFramebuffer = 0, msColour = 0, msDepth = 0, filteredColour = 0;
        unsigned framebuffer = 0, texture = 0; // resolved into, read by present()
        glm::ivec2 size{0, 0};
    };
    void allocate(Targets& t, glm::ivec2 size, Antialiasing antialiasing);
    void releaseTargets(Targets& t);
    void releaseTargets();
    // The view transform of the scene into `framebuffer` at the scene's size.
    void transform(unsigned framebuffer, const ColourSettings& colour, bool raw);
    void upscale(unsigned framebuffer, glm::ivec2 display);

    ShaderProgram displayProgram_; // the built-in curve
    ShaderProgram upscaleProgram_; // reduced frames up to the display
    ShaderProgram edgeFilterProgram_;
    bool softwareRasteriser_ = false;
    std::shared_ptr<const ColourConfig> colourConfig_;
    OcioDisplayPass ocioPass_;
    Status colourStatus_;
    std::string colourKeyFailed_; // the config|display|view colourStatus_ failed for: not tried again
    unsigned emptyVao_ = 0;
    // One set for each of Multisample, EdgeFilter and None: the viewport alternates between full and
    // reduced frames, and a switch must allocate nothing.
    Targets targets_[3];
    int current_ = 0; // the last begin()'s
    // A reduced frame after the view transform, before upscaling (RGBA8, the scene's size).
    unsigned displayFramebuffer_ = 0, displayTexture_ = 0;
    glm::ivec2 displaySize_{0, 0};
};

} // namespace strata::render
