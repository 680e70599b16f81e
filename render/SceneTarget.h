#pragma once
// The scene-linear HDR target every Strata renderer draws into (RGBA16F, 4x multisampled by default,
// resolved into a texture), and the view transform out of it: exposure, then the OCIO display/view, or a
// built-in filmic sRGB curve when there is no config (or it lacks the project's display/view;
// colourError() says why). A scene smaller than the display (the viewport's frame budget) goes through
// the view transform at its own size, then up to the display with a bicubic filter (upscale.frag).

#include "ColourConfig.h"
#include "OcioDisplayPass.h"
#include "ProjectSettings.h"
#include "ShaderProgram.h"

#include <glm/vec2.hpp>

#include <memory>
#include <string>

namespace strata::render {

class SceneTarget {
public:
    // With a context current; false with error() set when the display shader does not build.
    bool initialize();
    // Binds the target at `size` with `samples` per pixel (reallocated when either changes), viewport
    // set and cleared.
    void begin(glm::ivec2 size, int samples = kSamples);
    // Resolves the samples into the texture present() reads.
    void resolve();
    void setColourConfig(std::shared_ptr<const ColourConfig> config);
    // The last scene into `framebuffer` at its origin; `raw` passes values through (debug views).
    // `display`: the framebuffer's size when the scene was drawn smaller (upscaled to it); zero or the
    // scene's size: drawn 1:1.
    void present(GLuint framebuffer, const ColourSettings& colour, bool raw, glm::ivec2 display = {0, 0});
    const std::string& colourError() const { return colourError_; }
    // The last scene's scene-linear pixels, RGBA half floats, rows bottom-up.
    void read(uint16_t* rgbaHalf);
    void release();

    // The last begin()'s size.
    glm::ivec2 size() const { return targets_[current_].size; }
    const std::string& error() const { return error_; }
    // A vertex array with no attributes, for full-screen passes.
    GLuint emptyVertexArray() const { return emptyVao_; }

    static constexpr int kSamples = 4;

private:
    struct Targets {
        GLuint msFramebuffer = 0, msColour = 0, msDepth = 0; // drawn into (multisampled or not)
        GLuint framebuffer = 0, texture = 0;                 // resolved into, read by present()
        glm::ivec2 size{0, 0};
        int samples = -1;
    };
    void releaseTargets(Targets& t);
    void releaseTargets();
    // The view transform of the scene into `framebuffer` at the scene's size.
    void transform(GLuint framebuffer, const ColourSettings& colour, bool raw);
    void upscale(GLuint framebuffer, glm::ivec2 display);

    ShaderProgram displayProgram_; // the built-in curve
    ShaderProgram upscaleProgram_; // reduced frames up to the display
    std::shared_ptr<const ColourConfig> colourConfig_;
    OcioDisplayPass ocioPass_;
    std::string colourError_, error_;
    GLuint emptyVao_ = 0;
    Targets targets_[2]; // multisampled frames' and the others' (the frame budget's reduced ones)
    int current_ = 0;    // the last begin()'s
    // A reduced frame after the view transform, before upscaling (RGBA8, the scene's size).
    GLuint displayFramebuffer_ = 0, displayTexture_ = 0;
    glm::ivec2 displaySize_{0, 0};
};

} // namespace strata::render
