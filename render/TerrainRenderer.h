#pragma once
// Draws the terrain, with whatever GL context is current (a QOpenGLWidget's or a headless EGL one): the
// GPU mesher's mesh, or a CPU mesh uploaded here, shaded by shaders/terrain.frag (triplanar texturing,
// normal mapping and parallax per projection, sun with its shadow (SunShadowMap), sky ambient scaled by
// AO, fog, debug views). A frame is drawn in two steps, as every Strata renderer does:
//   renderScene()  the scene into an internal scene-linear HDR target (RGBA16F, 4x multisampled, resolved),
//   present()      the view transform from that target into the framebuffer the caller gives.
// renderScene() can also be issued in steps of bounded work (beginScene(), renderStep()), so that a caller
// can spread a costly frame over event-loop turns (RestFrame.h: the viewport's frame at rest).
// GL-free header: GL object names are `unsigned` (GLuint).

#include "ColourConfig.h"
#include "GpuTextureCache.h"
#include "Mesh.h"
#include "PreviewFrame.h"
#include "Project.h"
#include "ProjectSettings.h"
#include "RenderStatus.h"
#include "SceneTarget.h"
#include "ShaderProgram.h"
#include "SteppedScene.h"
#include "SunShadowMap.h"
#include "TerrainTextures.h"
#include "TextureUpload.h"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <map>
#include <string>

namespace strata::render {

class GpuTerrainMesher;

class TerrainRenderer final : public SteppedScene {
public:
    ~TerrainRenderer();

    // With a context current; fails, naming it, when the context is too old or not even the error shader
    // builds. A shader that fails to build is drawn with the error shader instead: initialize() succeeds
    // and shaderStatus() names the failure.
    Status initialize();
    // Ok when every shader and pass built; otherwise what did not (and is drawn by a stand-in).
    const Status& shaderStatus() const { return shaderStatus_; }
    // The CPU mesh to draw; drawn unless a GPU mesher is set.
    void upload(const Mesh& mesh);
    // A coarse version of it (the progressive rebuild's first stage), drawn instead by frames whose
    // quality asks for it (FrameQuality::coarseMesh); an empty mesh: none.
    void uploadCoarse(const Mesh& mesh);
    // The GPU path's coarse mesh: another mesher's (nullptr: none). Not owned. Call it again whenever the
    // mesher swaps in another mesh, as for setGpuMesher().
    void setCoarseGpuMesher(const GpuTerrainMesher* mesher);
    bool hasCoarseMesh() const;
    // Draws the GPU mesher's current mesh instead (nullptr: the uploaded mesh again). Not owned. Call it
    // again (the same mesher) whenever the mesher swaps in another mesh: each call is a new mesh for the
    // sun's shadow map, which is drawn again only for a new mesh or another sun.
    void setGpuMesher(const GpuTerrainMesher* mesher);
    // The images of the four projections; uploaded once per image.
    void setTextures(const TriplanarImages& images);
    void renderScene(const PreviewFrame& frame);
    // The same scene in steps: beginScene(), then renderStep() until it returns false. A step draws at
    // most `trianglesPerStep` triangles of the CPU mesh (the shadow map's pass and the scene's), or one
    // pass (the background, the GPU mesher's mesh, the resolve); the image is the one renderScene() draws.
    // The resolve (the edge filter) is kResolveBands steps of rows. Anything else drawn in between (another
    // renderScene(), present()) ends the steps: begin again.
    void beginScene(const PreviewFrame& frame, size_t trianglesPerStep);
    // Issues the next step; false when there was none left (the scene is resolved, present() may follow).
    bool renderStep() override;
    // How many times the sun's shadow map was drawn (its first step), since initialize().
    uint64_t shadowMapDraws() const { return shadowMapDraws_; }
    // The OCIO config whose display/view transforms present() applies; without one (or when the
    // project's display/view is not in it) a built-in filmic sRGB curve stands in, and colourStatus() says
    // why.
    void setColourConfig(std::shared_ptr<const ColourConfig> config)
    {
        target_.setColourConfig(std::move(config));
    }
    // The view transform (exposure, then the OCIO display/view; pass-through for debug views) of the last
    // scene into `framebuffer`, at its origin, the tile's size; or upscaled to `display` when the scene
    // was drawn smaller (FrameQuality::scale).
    void present(unsigned framebuffer, const ColourSettings& colour, glm::ivec2 display = {0, 0});
    void presentScene(unsigned framebuffer, const ColourSettings& colour) override { present(framebuffer, colour); }
    // Failed, naming the display/view, when the last present() fell back to the built-in curve.
    const Status& colourStatus() const { return target_.colourStatus(); }
    // The last scene's scene-linear pixels, RGBA half floats, rows bottom-up.
    void readScene(uint16_t* rgbaHalf) { target_.read(rgbaHalf); }
    // Frees every GL object; call with the same context current (QOpenGLWidget::aboutToBeDestroyed).
    void release();

    size_t triangleCount() const;
    // What a frame at `quality` draws: the coarse mesh's triangles when it draws that one.
    size_t triangleCount(const FrameQuality& quality) const;
    glm::ivec2 sceneSize() const { return target_.size(); }

    static constexpr int kResolveBands = 4;
    static constexpr int kRequiredMajor = 4;
    static constexpr int kRequiredMinor = 3;

private:
    ShaderProgram terrainProgram_;
    ShaderProgram backgroundProgram_;
    SceneTarget target_;
    struct MeshBuffers {
        unsigned vao = 0, vertices = 0, indices = 0; // GL names (GLuint)
        size_t indexCount = 0;
    };
    void create(MeshBuffers& b);
    void upload(MeshBuffers& b, const Mesh& mesh);
    void release(MeshBuffers& b);
    // The sun's shadow map for frame `f` drawing the coarse mesh or not, false when the frame draws no
    // shadows; `key` gets what the map must be drawn for (it is stale unless shadow_.isFor(key)).
    bool shadowKey(const PreviewFrame& f, bool coarse, SunShadowMap::Key& key) const;
    // The mesh's triangles [first, first + count) (the CPU mesh's; the GPU mesher's whole mesh in one).
    void drawMesh(bool coarse, size_t first, size_t count) const;
    size_t drawnTriangles(bool coarse) const;
    // The terrain program with frame `f`'s uniforms and textures bound.
    void useTerrainProgram(const PreviewFrame& f, const glm::mat4& viewProjection, bool shadows) const;

    // The steps of the scene begun by beginScene().
    struct Steps {
        enum class Phase { Shadow, Scene, Resolve, Done } phase = Phase::Done;
        PreviewFrame frame;
        bool coarse = false, shadows = false;
        SunShadowMap::Key shadowKey;
        size_t perStep = 0;
        size_t shadowDrawn = 0, sceneDrawn = 0; // triangles issued so far
        bool sceneBegun = false;
        int resolvedBands = 0;
        glm::mat4 viewProjection{1.0f};
        // What each pass bound, restored by its later steps (GL names, the viewport).
        unsigned shadowFramebuffer = 0, shadowProgram = 0;
        glm::ivec4 shadowViewport{0};
        float shadowOffsetFactor = 0.0f, shadowOffsetUnits = 0.0f;
    };
    void shadowStep();
    void sceneStep();
    void resolveStep();
    Steps steps_;
    uint64_t shadowMapDraws_ = 0;

    MeshBuffers full_, coarse_;
    // Each upload's number (0: none yet) and its bounding box: what the shadow map is fitted to.
    uint64_t uploads_ = 0, fullUpload_ = 0, coarseUpload_ = 0;
    uint64_t gpuUpload_ = 0, coarseGpuUpload_ = 0; // the same for each setGpuMesher()/setCoarseGpuMesher()
    glm::vec3 fullMin_{0.0f}, fullMax_{0.0f}, coarseMin_{0.0f}, coarseMax_{0.0f};
    SunShadowMap shadow_;
    DebugView lastDebug_ = DebugView::Shaded;
    const GpuTerrainMesher* gpuMesher_ = nullptr;
    const GpuTerrainMesher* coarseGpuMesher_ = nullptr;
    TriplanarImages images_;
    GpuTextureCache textures_;                  // of images_
    GpuTexture grey_, flatNormal_, flatHeight_; // stand-ins for a projection with no set
    Status shaderStatus_;
};

} // namespace strata::render
