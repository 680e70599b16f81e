#pragma once
// Draws the material view, with whatever GL context is current: 1 to 4 panes side by side (or two panes
// split by an A/B wipe line), each a shape with its own texture set, technique and height factor, all
// seen through one orbit camera and lit by one sun; each pane labelled with its settings. Shaded by
// shaders/material.frag with the techniques of shaders/parallax.glsl. Two steps like every renderer:
// renderScene() into the scene-linear HDR target, present() through the view transform. The scene can
// also be issued in steps of bounded work (beginScene(), renderStep(): RestFrame.h, the viewport's frame
// at rest): bands of each pane's rows, then the resolve in bands, then the rules and labels.

#include "ColourConfig.h"
#include "GpuTextureCache.h"
#include "LabelText.h"
#include "MaterialFrame.h"
#include "SceneTarget.h"
#include "RenderStatus.h"
#include "ShaderProgram.h"
#include "SteppedScene.h"
#include "TerrainTextures.h"

#include <cstddef>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace strata::render {

class MaterialRenderer final : public SteppedScene {
public:
    ~MaterialRenderer();

    // With a context current. Failed: nothing can be drawn (not even the error shader builds). A shader
    // that fails to build is drawn with the error shader instead and named by shaderStatus().
    Status initialize();
    // Each pane's images, in pane order (albedo, normal, height; missing maps draw neutral stand-ins).
    void setPaneImages(const std::vector<ProjectionImages>& images);
    void renderScene(const MaterialFrame& frame);
    // The same scene in steps: beginScene(), then renderStep() until it returns false. A step shades at
    // most `pixelsPerStep` pixels of one pane (a band of its rows: the shapes are a few thousand
    // triangles, the cost is the parallax march per pixel), or a band of the resolve, or the rules and
    // labels; the image is the one renderScene() draws. Anything drawn in between (another renderScene(),
    // present()) ends the steps: begin again.
    void beginScene(const MaterialFrame& frame, size_t pixelsPerStep);
    bool renderStep() override;
    void presentScene(unsigned framebuffer, const ColourSettings& colour) override { present(framebuffer, colour); }
    void setColourConfig(std::shared_ptr<const ColourConfig> config)
    {
        target_.setColourConfig(std::move(config));
    }
    // Into `framebuffer` (a GL name) at its origin; upscaled to `display` when the scene was drawn smaller.
    void present(unsigned framebuffer, const ColourSettings& colour, glm::ivec2 display = {0, 0})
    {
        target_.present(framebuffer, colour, false, display);
    }
    // Failed when the project's display/view is not in the config (the built-in curve stands in).
    const Status& colourStatus() const { return target_.colourStatus(); }
    void readScene(uint16_t* rgbaHalf) { target_.read(rgbaHalf); }
    void release();

    // Failed, naming them, when some part drew degraded after initialize(): a shader replaced by the error
    // shader, the display target's upscale or edge filter, the labels.
    const Status& shaderStatus() const { return shaderStatus_; }
    glm::ivec2 sceneSize() const { return target_.size(); }

private:
    struct ShapeBuffers {
        unsigned vao = 0, vertices = 0, indices = 0; // GL names (GLuint)
        int indexCount = 0;
        glm::vec2 uvMax{1.0f};
        bool used = false;
    };
    const ShapeBuffers& shape(MaterialShape shape, float tiling);
    void drawPane(const MaterialFrame& f, size_t pane, const glm::ivec4& rect, const glm::ivec4& tile,
                  const glm::ivec4& scissor);
    std::vector<Label> labelsOf(const MaterialFrame& f, const std::vector<glm::ivec4>& rects) const;
    // In the tile's pixels, a rectangle of the whole image cut to the tile.
    glm::ivec4 inTile(const glm::ivec4& rect) const;
    void resolveStep();
    void overlayStep();

    // The resolve (the edge filter, a full-screen pass) in steps: this many bands of rows.
    static constexpr int kResolveBands = 4;
    // Rows a band's edges fall on where it can: the tiles llvmpipe bins in (harmless elsewhere).
    static constexpr int kBandAlignment = 64;
    // The steps of the scene begun by beginScene().
    struct Band {
        size_t pane = 0;
        glm::ivec4 scissor{0}; // in the tile's pixels
    };
    struct Steps {
        enum class Phase { Panes, Resolve, Overlay, Done } phase = Phase::Done;
        MaterialFrame frame;
        glm::ivec4 tile{0};
        std::vector<glm::ivec4> rects; // the panes' rectangles in the whole image
        std::vector<Band> bands;       // what the pane steps shade, in order
        size_t bandsDrawn = 0;
        int resolveBands = 1, resolvedBands = 0;
    };
    Steps steps_;

    ShaderProgram materialProgram_, backgroundProgram_;
    SceneTarget target_;
    LabelText labels_;
    std::map<std::pair<int, float>, ShapeBuffers> shapes_; // by (shape, tiling)
    std::vector<ProjectionImages> images_;
    GpuTextureCache textures_;
    GpuTexture grey_, flatNormal_, flatHeight_;
    Status shaderStatus_;
};

} // namespace strata::render
