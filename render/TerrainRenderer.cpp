#include "TerrainRenderer.h"

#include "GpuTerrainMesher.h"
#include "OrbitCamera.h"
#include "TerrainVertex.h"

#include <glm/common.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/trigonometric.hpp>
#include <glm/vector_relational.hpp>

#include <algorithm>
#include <limits>
#include <cmath>
#include <vector>

namespace strata::render {

// The shadow map's texture unit, after the twelve of the triplanar sets (shaders/terrain.frag's binding).
constexpr int kShadowUnit = 12;

PreviewFrame terrainFrame(const Project& project, int width, int height)
{
    PreviewFrame f;
    f.camera = project.camera;
    f.light = project.light;
    f.material = project.material;
    f.triplanar = project.triplanar;
    f.normals = project.mesh.normals;
    f.debug = project.view.debug;
    f.width = width;
    f.height = height;
    f.volumeMin = project.grid.boundsMin;
    f.volumeMax = project.grid.boundsMax;
    return f;
}

TerrainRenderer::~TerrainRenderer() = default; // GL objects need release() with a context

Status TerrainRenderer::initialize()
{
    shaderStatus_ = {};
    const int version = epoxy_gl_version();
    if (version < kRequiredMajor * 10 + kRequiredMinor)
        return fail("Strata needs OpenGL " + std::to_string(kRequiredMajor) + "." + std::to_string(kRequiredMinor) +
                    " core; this context is OpenGL " + std::to_string(version / 10) + "." +
                    std::to_string(version % 10) + " (" + reinterpret_cast<const char*>(glGetString(GL_RENDERER)) +
                    ")");
    // A program that fails to build is replaced by the error shader (magenta stripes) and reported;
    // the renderer keeps working.
    std::string problems;
    const auto note = [&problems](const Status& s) {
        if (!s) problems += (problems.empty() ? "" : "\n") + s.message();
    };
    for (auto [program, vs, fs] : {std::tuple{&terrainProgram_, "terrain.vert", "terrain.frag"},
                                   std::tuple{&backgroundProgram_, "background.vert", "background.frag"}}) {
        Status built = program->build(vs, fs);
        if (built) continue;
        note(built);
        // Not even the error shader: no GL worth using.
        if (Status stand = program->build(vs, "error.frag"); !stand) return fail(problems + "\n" + stand.message());
    }
    note(target_.initialize());
    create(full_);
    create(coarse_);
    // No shadow map (a driver without depth textures to render into): the sun shines unshadowed.
    note(shadow_.initialize());
    grey_ = uploadSolidTexture(3, {0.3f, 0.3f, 0.3f});
    flatNormal_ = uploadSolidTexture(3, {0.5f, 0.5f, 1.0f});
    flatHeight_ = uploadSolidTexture(1, {1.0f});
    if (!problems.empty()) shaderStatus_ = fail(problems);
    return {};
}

void TerrainRenderer::create(MeshBuffers& b)
{
    glGenVertexArrays(1, &b.vao);
    glGenBuffers(1, &b.vertices);
    glGenBuffers(1, &b.indices);
    configureTerrainVertexArray(b.vao);
}

void TerrainRenderer::release(MeshBuffers& b)
{
    if (b.vertices) glDeleteBuffers(1, &b.vertices);
    if (b.indices) glDeleteBuffers(1, &b.indices);
    if (b.vao) glDeleteVertexArrays(1, &b.vao);
    b = {};
}

// The box of a mesh's positions (empty for no vertices).
static void boundsOf(const Mesh& mesh, glm::vec3& lo, glm::vec3& hi)
{
    lo = glm::vec3(0.0f);
    hi = glm::vec3(0.0f);
    if (mesh.positions.empty()) return;
    lo = hi = mesh.positions.front();
    for (const glm::vec3& p : mesh.positions) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
}

void TerrainRenderer::upload(const Mesh& mesh)
{
    upload(full_, mesh);
    fullUpload_ = ++uploads_;
    boundsOf(mesh, fullMin_, fullMax_);
}

void TerrainRenderer::uploadCoarse(const Mesh& mesh)
{
    upload(coarse_, mesh);
    coarseUpload_ = ++uploads_;
    boundsOf(mesh, coarseMin_, coarseMax_);
}

void TerrainRenderer::upload(MeshBuffers& b, const Mesh& mesh)
{
    if (!b.vao) return;
    std::vector<TerrainVertex> vertices(mesh.vertexCount());
    for (size_t v = 0; v < mesh.vertexCount(); ++v) {
        TerrainVertex& o = vertices[v];
        for (int a = 0; a < 3; ++a) o.position[a] = mesh.positions[v][a];
        for (int a = 0; a < 3; ++a) o.normal[a] = mesh.normals[v][a];
        o.ao = mesh.ao.empty() ? 1.0f : mesh.ao[v];
        o.unused = 0.0f;
    }
    glBindBuffer(GL_ARRAY_BUFFER, b.vertices);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size() * sizeof(TerrainVertex)), vertices.data(),
                 GL_STATIC_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glBindVertexArray(b.vao);
    glBindVertexBuffer(0, b.vertices, 0, sizeof(TerrainVertex));
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b.indices);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(mesh.indices.size() * sizeof(uint32_t)),
                 mesh.indices.data(), GL_STATIC_DRAW);
    glBindVertexArray(0);
    b.indexCount = mesh.indices.size();
}

void TerrainRenderer::setGpuMesher(const GpuTerrainMesher* mesher)
{
    gpuMesher_ = mesher;
    gpuUpload_ = ++uploads_; // another mesh (the mesher's swaps come through here): the shadow map is stale
}

void TerrainRenderer::setCoarseGpuMesher(const GpuTerrainMesher* mesher)
{
    coarseGpuMesher_ = mesher;
    coarseGpuUpload_ = ++uploads_;
}

bool TerrainRenderer::hasCoarseMesh() const
{
    if (gpuMesher_) return coarseGpuMesher_ && coarseGpuMesher_->stats().triangles > 0;
    return coarse_.indexCount > 0;
}

size_t TerrainRenderer::triangleCount(const FrameQuality& quality) const
{
    if (!quality.coarseMesh || !hasCoarseMesh()) return triangleCount();
    return gpuMesher_ ? coarseGpuMesher_->stats().triangles : coarse_.indexCount / 3;
}

size_t TerrainRenderer::triangleCount() const
{
    return gpuMesher_ ? gpuMesher_->stats().triangles : full_.indexCount / 3;
}

void TerrainRenderer::setTextures(const TriplanarImages& images)
{
    textures_.keepOnly(imagesOf({images.begin(), images.end()}));
    images_ = images;
}

size_t TerrainRenderer::drawnTriangles(bool coarse) const
{
    return triangleCount(FrameQuality{1.0f, Antialiasing::Auto, 0, coarse, true});
}

void TerrainRenderer::drawMesh(bool coarse, size_t first, size_t count) const
{
    if (gpuMesher_) {
        (coarse ? coarseGpuMesher_ : gpuMesher_)->draw(); // one indirect draw per block: not split
        return;
    }
    const MeshBuffers& b = coarse ? coarse_ : full_;
    first = std::min(first, b.indexCount / 3);
    count = std::min(count, b.indexCount / 3 - first);
    if (count == 0) return;
    glBindVertexArray(b.vao);
    glDrawElements(GL_TRIANGLES, GLsizei(count * 3), GL_UNSIGNED_INT,
                   reinterpret_cast<const void*>(first * 3 * sizeof(uint32_t)));
}

bool TerrainRenderer::shadowKey(const PreviewFrame& f, bool coarse, SunShadowMap::Key& key) const
{
    if (!f.light.shadows || !f.quality.shadows || f.debug != DebugView::Shaded || !shadow_.texture()) return false;
    key.sun = sunDirection(f.light);
    if (key.sun.y <= 0.0f) return false; // a sun at or under the horizon lights nothing to shadow
    if (gpuMesher_) {
        key.boxMin = f.volumeMin;
        key.boxMax = f.volumeMax;
        key.mesh = coarse ? coarseGpuUpload_ : gpuUpload_; // each setGpuMesher() is a new mesh
    } else {
        key.boxMin = coarse ? coarseMin_ : fullMin_;
        key.boxMax = coarse ? coarseMax_ : fullMax_;
        key.mesh = coarse ? coarseUpload_ : fullUpload_;
    }
    return !glm::any(glm::greaterThanEqual(key.boxMin, key.boxMax));
}

void TerrainRenderer::renderScene(const PreviewFrame& f)
{
    beginScene(f, std::numeric_limits<size_t>::max());
    while (renderStep()) {
    }
}

void TerrainRenderer::beginScene(const PreviewFrame& f, size_t trianglesPerStep)
{
    // A shadow map whose steps stopped part-way is not the map of its key.
    if (steps_.phase == Steps::Phase::Shadow && steps_.shadowDrawn > 0) shadow_.invalidate();
    steps_ = {};
    steps_.frame = f;
    steps_.perStep = std::max<size_t>(trianglesPerStep, 1);
    steps_.coarse = f.quality.coarseMesh && hasCoarseMesh();
    // The map is drawn before the scene target is bound: its pass binds a framebuffer and viewport of its own.
    steps_.shadows = triangleCount() > 0 && shadowKey(f, steps_.coarse, steps_.shadowKey);
    const bool mapStale = steps_.shadows && !shadow_.isFor(steps_.shadowKey);
    steps_.phase = mapStale ? Steps::Phase::Shadow : Steps::Phase::Scene;
}

bool TerrainRenderer::renderStep()
{
    switch (steps_.phase) {
    case Steps::Phase::Shadow:
        shadowStep();
        return true;
    case Steps::Phase::Scene:
        sceneStep();
        return true;
    case Steps::Phase::Resolve:
        resolveStep();
        return true;
    case Steps::Phase::Done:
        break;
    }
    return false;
}

void TerrainRenderer::shadowStep()
{
    Steps& s = steps_;
    if (s.shadowDrawn == 0) {
        shadow_.begin(s.shadowKey); // binds the map's pass and clears it
        ++shadowMapDraws_;
        // What the pass bound, for its later steps.
        GLint framebuffer = 0, program = 0;
        glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &framebuffer);
        glGetIntegerv(GL_CURRENT_PROGRAM, &program);
        glGetIntegerv(GL_VIEWPORT, &s.shadowViewport.x);
        glGetFloatv(GL_POLYGON_OFFSET_FACTOR, &s.shadowOffsetFactor);
        glGetFloatv(GL_POLYGON_OFFSET_UNITS, &s.shadowOffsetUnits);
        s.shadowFramebuffer = unsigned(framebuffer);
        s.shadowProgram = unsigned(program);
    } else {
        glBindFramebuffer(GL_FRAMEBUFFER, s.shadowFramebuffer);
        glViewport(s.shadowViewport.x, s.shadowViewport.y, s.shadowViewport.z, s.shadowViewport.w);
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
        glDepthMask(GL_TRUE);
        glDisable(GL_CULL_FACE);
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(s.shadowOffsetFactor, s.shadowOffsetUnits);
        glUseProgram(s.shadowProgram);
    }
    const size_t total = drawnTriangles(s.coarse);
    const size_t count = gpuMesher_ ? total : std::min(s.perStep, total - s.shadowDrawn);
    drawMesh(s.coarse, s.shadowDrawn, count);
    s.shadowDrawn += count;
    if (s.shadowDrawn < total && count > 0) {
        glBindVertexArray(0);
        glUseProgram(0);
        return;
    }
    shadow_.end();
    s.phase = Steps::Phase::Scene;
}

void TerrainRenderer::resolveStep()
{
    Steps& s = steps_;
    // In steps, the edge filter (a full-screen pass: ~150 ms of llvmpipe's rasterising at 1280x720) runs
    // a band of rows at a time.
    const int bands = s.perStep == std::numeric_limits<size_t>::max() ? 1 : kResolveBands;
    target_.resolveBand(s.resolvedBands, bands);
    if (++s.resolvedBands >= bands) s.phase = Steps::Phase::Done;
}

void TerrainRenderer::useTerrainProgram(const PreviewFrame& f, const glm::mat4& vp, bool shadows) const
{
    const glm::vec3 sun = sunDirection(f.light);
    const glm::vec3 eye = OrbitCamera::eye(f.camera);
    const ShaderProgram& p = terrainProgram_;
    glUseProgram(p.id());
    glUniformMatrix4fv(p.uniform("u_viewProjection"), 1, GL_FALSE, glm::value_ptr(vp));
    glUniform3fv(p.uniform("u_eye"), 1, glm::value_ptr(eye));
    glUniform3fv(p.uniform("u_sunDirection"), 1, glm::value_ptr(sun));
    const glm::vec3 sunColour = f.light.colour * f.light.intensity;
    glUniform3fv(p.uniform("u_sunColour"), 1, glm::value_ptr(sunColour));
    glUniform1f(p.uniform("u_skyIntensity"), f.light.skyIntensity);
    glUniform1f(p.uniform("u_fogDensity"), f.light.fogDensity);
    glUniform1i(p.uniform("u_debugView"), int(f.debug));
    glUniform1i(p.uniform("u_faceNormals"), f.normals == MeshNormals::Face ? 1 : 0);
    glUniform1f(p.uniform("u_triplanarScale"), f.triplanar.scale);
    glUniform1f(p.uniform("u_blendSharpness"), f.triplanar.blendSharpness);
    // A reduced frame (a layer cap: the frame budget's, while something moves) skips the relief's
    // self-shadowing, a second march per projection: on llvmpipe it put the navigation frame over
    // its 100 ms budget (107-131 ms against 98 ms without). The resting frame draws it.
    ParallaxTechnique technique = f.material.technique;
    if (f.quality.layerCap > 0 && technique == ParallaxTechnique::OcclusionShadowed)
        technique = ParallaxTechnique::Occlusion;
    glUniform1i(p.uniform("u_technique"), int(technique));
    glUniform1f(p.uniform("u_heightFactor"), f.material.heightFactor);
    const LayerRange layers = cappedLayers(f.material.minLayers, f.material.maxLayers, f.quality.layerCap);
    glUniform1i(p.uniform("u_minLayers"), layers.minLayers);
    glUniform1i(p.uniform("u_maxLayers"), layers.maxLayers);
    for (int projection = 0; projection < 4; ++projection) {
        const ProjectionImages& images = images_[size_t(projection)];
        const GLuint units[3] = {textures_.idFor(images.albedo, grey_.id),
                                 textures_.idFor(images.normal, flatNormal_.id),
                                 textures_.idFor(images.height, flatHeight_.id)};
        for (int map = 0; map < 3; ++map) {
            glActiveTexture(GL_TEXTURE0 + GLenum(projection * 3 + map));
            glBindTexture(GL_TEXTURE_2D, units[map]);
        }
    }
    glUniform1i(p.uniform("u_shadows"), shadows ? 1 : 0);
    glUniformMatrix4fv(p.uniform("u_shadowMatrix"), 1, GL_FALSE, glm::value_ptr(shadow_.worldToMap()));
    glUniform1f(p.uniform("u_shadowTexel"), shadow_.texelWorld());
    glActiveTexture(GL_TEXTURE0 + kShadowUnit);
    glBindTexture(GL_TEXTURE_2D, shadow_.texture()); // bound either way: llvmpipe samples both sides of an if
    glActiveTexture(GL_TEXTURE0);
}

void TerrainRenderer::sceneStep()
{
    Steps& s = steps_;
    const PreviewFrame& f = s.frame;
    const glm::ivec4 tile = f.tile.z > 0 ? f.tile : glm::ivec4(0, 0, f.width, f.height);
    // The tile's part of the whole image in NDC; the projection is scaled and shifted so it fills the tile.
    const glm::vec2 lo = glm::vec2(tile.x, tile.y) / glm::vec2(f.width, f.height) * 2.0f - 1.0f;
    const glm::vec2 hi =
        glm::vec2(tile.x + tile.z, tile.y + tile.w) / glm::vec2(f.width, f.height) * 2.0f - 1.0f;
    const size_t total = triangleCount() > 0 ? drawnTriangles(s.coarse) : 0;
    if (!s.sceneBegun) {
        // The first step: the target and the background (one cheap full-screen pass).
        s.sceneBegun = true;
        target_.begin({tile.z, tile.w}, f.quality.antialiasing);
        lastDebug_ = f.debug;
        glDisable(GL_DEPTH_TEST);
        glUseProgram(backgroundProgram_.id());
        glUniform4f(backgroundProgram_.uniform("u_ndcRect"), lo.x, lo.y, hi.x, hi.y);
        glUniform1f(backgroundProgram_.uniform("u_skyIntensity"), f.light.skyIntensity);
        glBindVertexArray(target_.emptyVertexArray());
        glDrawArrays(GL_TRIANGLES, 0, 3);
        const float aspect = float(f.width) / float(std::max(f.height, 1));
        const float far = std::max(100.0f, f.camera.distance * 4.0f);
        const glm::vec2 scale = 2.0f / (hi - lo), offset = -(hi + lo) / (hi - lo);
        glm::mat4 toTile(1.0f);
        toTile[0][0] = scale.x;
        toTile[1][1] = scale.y;
        toTile[3][0] = offset.x;
        toTile[3][1] = offset.y;
        s.viewProjection = toTile * OrbitCamera::projection(f.camera, aspect, far * 1e-4f, far) *
                           OrbitCamera::view(f.camera);
    } else {
        target_.resume();
    }
    if (s.sceneDrawn < total) {
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
        glDepthMask(GL_TRUE);
        glDisable(GL_CULL_FACE); // cut-open volumes show their inside at the grid boundary
        useTerrainProgram(f, s.viewProjection, s.shadows);
        const size_t count = gpuMesher_ ? total : std::min(s.perStep, total - s.sceneDrawn);
        drawMesh(s.coarse, s.sceneDrawn, count);
        s.sceneDrawn += std::max<size_t>(count, 1);
    }
    glBindVertexArray(0);
    glUseProgram(0);
    if (s.sceneDrawn >= total) s.phase = Steps::Phase::Resolve;
}

void TerrainRenderer::present(unsigned framebuffer, const ColourSettings& colour, glm::ivec2 display)
{
    target_.present(framebuffer, colour, lastDebug_ != DebugView::Shaded, display);
}

void TerrainRenderer::release()
{
    terrainProgram_.release();
    backgroundProgram_.release();
    target_.release();
    textures_.release();
    images_ = {};
    for (GpuTexture* t : {&grey_, &flatNormal_, &flatHeight_}) releaseTexture(*t);
    shadow_.release();
    release(full_);
    release(coarse_);
}

} // namespace strata::render
