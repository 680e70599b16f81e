#include "MaterialRenderer.h"

#include "MaterialLayout.h"
#include "MaterialPresets.h"
#include "OrbitCamera.h"
#include "ShapeMesh.h"

#include <epoxy/gl.h>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cstddef>
#include <limits>

namespace strata::render {

MaterialFrame materialFrame(const Project& project, int width, int height)
{
    MaterialFrame f;
    f.panes = project.materials.panes;
    f.camera = project.materials.camera;
    f.light = project.light;
    f.wipe = project.materials.wipe && f.panes.size() >= 2;
    f.wipePosition = project.materials.wipePosition;
    f.width = width;
    f.height = height;
    return f;
}

int labelScale(int imageHeight)
{
    return std::max(1, (imageHeight + 500) / 1000);
}

MaterialRenderer::~MaterialRenderer() = default; // GL objects need release() with a context

Status MaterialRenderer::initialize()
{
    std::string degraded;
    auto note = [&](const Status& s) {
        if (!s) degraded += (degraded.empty() ? "" : "\n") + s.message();
    };
    for (auto [program, vs, fs] :
         {std::tuple{&materialProgram_, "material.vert", "material.frag"},
          std::tuple{&backgroundProgram_, "fullscreen.vert", "material_background.frag"}}) {
        Status built = program->build(vs, fs);
        if (built) continue;
        note(built);
        if (Status fallback = program->build(vs, "error.frag"); !fallback)
            return fail(degraded + "\n" + fallback.message()); // not even the error shader: no GL worth using
    }
    note(target_.initialize());
    note(labels_.initialize());
    shaderStatus_ = degraded.empty() ? Status() : Status(fail(degraded));
    grey_ = uploadSolidTexture(3, {0.3f, 0.3f, 0.3f});
    flatNormal_ = uploadSolidTexture(3, {0.5f, 0.5f, 1.0f});
    flatHeight_ = uploadSolidTexture(1, {1.0f});
    return {};
}

void MaterialRenderer::setPaneImages(const std::vector<ProjectionImages>& images)
{
    textures_.keepOnly(imagesOf(images));
    images_ = images;
}

const MaterialRenderer::ShapeBuffers& MaterialRenderer::shape(MaterialShape s, float tiling)
{
    ShapeBuffers& b = shapes_[{int(s), tiling}];
    b.used = true;
    if (b.vao) return b;
    const ShapeMesh mesh = makeShape(s, tiling);
    glGenVertexArrays(1, &b.vao);
    glGenBuffers(1, &b.vertices);
    glGenBuffers(1, &b.indices);
    glBindVertexArray(b.vao);
    glBindBuffer(GL_ARRAY_BUFFER, b.vertices);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(mesh.vertices.size() * sizeof(ShapeVertex)),
                 mesh.vertices.data(), GL_STATIC_DRAW);
    const struct {
        GLint size;
        size_t offset;
    } attributes[] = {{3, offsetof(ShapeVertex, position)},
                      {3, offsetof(ShapeVertex, normal)},
                      {4, offsetof(ShapeVertex, tangent)},
                      {2, offsetof(ShapeVertex, uv)}};
    for (GLuint i = 0; i < 4; ++i) {
        glEnableVertexAttribArray(i);
        glVertexAttribPointer(i, attributes[i].size, GL_FLOAT, GL_FALSE, sizeof(ShapeVertex),
                              reinterpret_cast<const void*>(attributes[i].offset));
    }
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b.indices);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(mesh.indices.size() * sizeof(uint32_t)),
                 mesh.indices.data(), GL_STATIC_DRAW);
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    b.indexCount = GLsizei(mesh.indices.size());
    b.uvMax = mesh.uvMax;
    return b;
}

void MaterialRenderer::drawPane(const MaterialFrame& f, size_t index, const glm::ivec4& rect,
                                const glm::ivec4& tile, const glm::ivec4& scissor)
{
    if (scissor.z <= 0 || scissor.w <= 0) return;
    const MaterialPane& pane = f.panes[index];
    glEnable(GL_SCISSOR_TEST);
    glScissor(scissor.x, scissor.y, scissor.z, scissor.w);

    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glUseProgram(backgroundProgram_.id());
    glUniform4f(backgroundProgram_.uniform("u_pane"), float(rect.x - tile.x), float(rect.y - tile.y),
                float(rect.z), float(rect.w));
    glBindVertexArray(target_.emptyVertexArray());
    glDrawArrays(GL_TRIANGLES, 0, 3);

    // The pane's own projection, placed on the pane's rectangle of the whole image, then on this tile.
    auto ndc = [&](glm::vec2 pixel) { return pixel / glm::vec2(f.width, f.height) * 2.0f - 1.0f; };
    const glm::vec2 paneLo = ndc(glm::vec2(rect.x, rect.y)),
                    paneHi = ndc(glm::vec2(rect.x + rect.z, rect.y + rect.w));
    const glm::vec2 tileLo = ndc(glm::vec2(tile.x, tile.y)),
                    tileHi = ndc(glm::vec2(tile.x + tile.z, tile.y + tile.w));
    auto affine = [](glm::vec2 scale, glm::vec2 offset) {
        glm::mat4 m(1.0f);
        m[0][0] = scale.x;
        m[1][1] = scale.y;
        m[3][0] = offset.x;
        m[3][1] = offset.y;
        return m;
    };
    const glm::mat4 toImage = affine((paneHi - paneLo) * 0.5f, (paneHi + paneLo) * 0.5f);
    const glm::mat4 toTile = affine(2.0f / (tileHi - tileLo), -(tileHi + tileLo) / (tileHi - tileLo));
    const float aspect = float(rect.z) / float(std::max(rect.w, 1));
    const float far = std::max(50.0f, f.camera.distance * 4.0f);
    const glm::mat4 vp = toTile * toImage * OrbitCamera::projection(f.camera, aspect, far * 1e-4f, far) *
                         OrbitCamera::view(f.camera);

    const ShapeBuffers& buffers = shape(pane.shape, pane.tiling);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glClear(GL_DEPTH_BUFFER_BIT); // panes overlap in depth: each starts clean (within the scissor)
    if (pane.shape == MaterialShape::Plane) {
        glDisable(GL_CULL_FACE);
    } else {
        glEnable(GL_CULL_FACE);
        glCullFace(GL_BACK);
    }
    const ShaderProgram& p = materialProgram_;
    glUseProgram(p.id());
    glUniformMatrix4fv(p.uniform("u_viewProjection"), 1, GL_FALSE, glm::value_ptr(vp));
    const glm::vec3 eye = OrbitCamera::eye(f.camera), sun = sunDirection(f.light);
    const glm::vec3 sunColour = f.light.colour * f.light.intensity;
    glUniform3fv(p.uniform("u_eye"), 1, glm::value_ptr(eye));
    glUniform3fv(p.uniform("u_sunDirection"), 1, glm::value_ptr(sun));
    glUniform3fv(p.uniform("u_sunColour"), 1, glm::value_ptr(sunColour));
    glUniform1f(p.uniform("u_skyIntensity"), f.light.skyIntensity);
    glUniform1i(p.uniform("u_technique"), int(pane.technique));
    glUniform1f(p.uniform("u_heightFactor"), pane.heightFactor);
    const LayerRange layers = cappedLayers(pane.minLayers, pane.maxLayers, f.quality.layerCap);
    glUniform1i(p.uniform("u_minLayers"), layers.minLayers);
    glUniform1i(p.uniform("u_maxLayers"), layers.maxLayers);
    glUniform1i(p.uniform("u_clipSilhouette"), pane.shape == MaterialShape::Plane ? 1 : 0);
    glUniform2f(p.uniform("u_uvMax"), buffers.uvMax.x, buffers.uvMax.y);
    const ProjectionImages none;
    const ProjectionImages& images = index < images_.size() ? images_[index] : none;
    const GLuint units[3] = {textures_.idFor(images.albedo, grey_.id),
                             textures_.idFor(images.normal, flatNormal_.id),
                             textures_.idFor(images.height, flatHeight_.id)};
    for (int map = 0; map < 3; ++map) {
        glActiveTexture(GL_TEXTURE0 + GLenum(map));
        glBindTexture(GL_TEXTURE_2D, units[map]);
    }
    glActiveTexture(GL_TEXTURE0);
    glBindVertexArray(buffers.vao);
    glDrawElements(GL_TRIANGLES, buffers.indexCount, GL_UNSIGNED_INT, nullptr);
    glBindVertexArray(0);
    glDisable(GL_CULL_FACE);
    glDisable(GL_SCISSOR_TEST);
}

std::vector<Label> MaterialRenderer::labelsOf(const MaterialFrame& f,
                                              const std::vector<glm::ivec4>& rects) const
{
    std::vector<Label> labels;
    const int scale = labelScale(f.height), margin = 8 * scale;
    // Bright enough to read as white after the view transform's highlight roll-off.
    const glm::vec4 text(3.0f, 3.0f, 3.0f, 1.0f);
    const QStringList paneLabels = materialPaneLabels(f.panes);
    for (size_t i = 0; i < f.panes.size() && i < rects.size(); ++i) {
        std::string words = paneLabels[qsizetype(i)].toStdString();
        if (f.wipe) words = std::string(i == 0 ? "A: " : "B: ") + words;
        const glm::ivec4& r = rects[i];
        // In a wipe, A's label stays left of the split line and B's right of it, wherever it is dragged.
        const int line = wipeLineX(f.wipePosition, f.width);
        const int width = !f.wipe ? r.z : i == 0 ? line - r.x : r.x + r.z - line;
        // Cut to its room, with an ellipsis to say so.
        const int room = width - 2 * margin - 2 * LabelText::kPadding * scale;
        const auto fits = size_t(std::max(room / (LabelText::kCellWidth * scale), 0));
        if (fits < 4) continue;
        if (words.size() > fits) words = words.substr(0, fits - 3) + "...";
        const glm::ivec2 box = LabelText::boxSize(words, scale);
        // Top left of its pane; in a wipe, B's label at the top right so the two never overlap.
        const int x = f.wipe && i == 1 ? r.x + r.z - margin - box.x : r.x + margin;
        labels.push_back({words, {x, r.y + r.w - margin - box.y}, text, {0.0f, 0.0f, 0.0f, 0.55f}});
    }
    return labels;
}

void MaterialRenderer::renderScene(const MaterialFrame& f)
{
    beginScene(f, std::numeric_limits<size_t>::max());
    while (renderStep()) {
    }
}

glm::ivec4 MaterialRenderer::inTile(const glm::ivec4& r) const
{
    const glm::ivec4& tile = steps_.tile;
    const int x0 = std::max(r.x, tile.x), y0 = std::max(r.y, tile.y);
    const int x1 = std::min(r.x + r.z, tile.x + tile.z), y1 = std::min(r.y + r.w, tile.y + tile.w);
    return glm::ivec4(x0 - tile.x, y0 - tile.y, x1 - x0, y1 - y0);
}

void MaterialRenderer::beginScene(const MaterialFrame& f, size_t pixelsPerStep)
{
    steps_ = {};
    Steps& s = steps_;
    s.frame = f;
    s.tile = f.tile.z > 0 ? f.tile : glm::ivec4(0, 0, f.width, f.height);
    s.rects = materialPaneRects(int(f.panes.size()), f.width, f.height, f.wipe);
    const bool stepped = pixelsPerStep != std::numeric_limits<size_t>::max();
    s.resolveBands = stepped ? kResolveBands : 1;
    // Multisampled, a pane is one step: llvmpipe rasterises a scissored band's first row of samples
    // differently from the same row drawn whole (shape edges differ there), and a GPU, where 4x MSAA is
    // the default, draws a pane within any frame budget.
    const bool whole = !stepped || target_.resolved(f.quality.antialiasing) == Antialiasing::Multisample;
    // What each pane shows: its rectangle, or in a wipe its side of the line; cut into bands of rows.
    const int lineX = wipeLineX(f.wipePosition, f.width);
    for (size_t i = 0; i < s.rects.size(); ++i) {
        glm::ivec4 visible = s.rects[i];
        if (f.wipe)
            visible = i == 0 ? glm::ivec4(0, 0, lineX, f.height) : glm::ivec4(lineX, 0, f.width - lineX, f.height);
        const glm::ivec4 scissor = inTile(visible);
        if (scissor.z <= 0 || scissor.w <= 0) continue;
        if (whole) {
            s.bands.push_back({i, scissor});
            continue;
        }
        // Band edges on whole rows of the rasteriser's tiles, where a band allows it (llvmpipe bins in
        // 64-pixel tiles: a tile cut by two bands is set up twice).
        int rows = int(std::clamp<size_t>(pixelsPerStep / size_t(scissor.z), 1, size_t(scissor.w)));
        if (rows < scissor.w && rows >= kBandAlignment) rows -= rows % kBandAlignment;
        const int top = scissor.y + scissor.w;
        for (int y = scissor.y; y < top;) {
            int next = std::min(y + rows, top);
            if (rows >= kBandAlignment && next < top) next -= next % kBandAlignment;
            if (next <= y) next = std::min(y + rows, top);
            s.bands.push_back({i, glm::ivec4(scissor.x, y, scissor.z, next - y)});
            y = next;
        }
    }
    s.phase = Steps::Phase::Panes;
}

bool MaterialRenderer::renderStep()
{
    Steps& s = steps_;
    switch (s.phase) {
    case Steps::Phase::Panes:
        if (s.bandsDrawn == 0) {
            // The first step: the target, cleared (no pane at all leaves it black).
            target_.begin({s.tile.z, s.tile.w}, s.frame.quality.antialiasing);
            for (auto& [key, buffers] : shapes_) buffers.used = false;
        } else {
            target_.resume();
        }
        if (s.bandsDrawn < s.bands.size()) {
            const Band& band = s.bands[s.bandsDrawn++];
            drawPane(s.frame, band.pane, s.rects[band.pane], s.tile, band.scissor);
        }
        if (s.bandsDrawn >= s.bands.size()) s.phase = Steps::Phase::Resolve;
        return true;
    case Steps::Phase::Resolve:
        resolveStep();
        return true;
    case Steps::Phase::Overlay:
        overlayStep();
        return true;
    case Steps::Phase::Done:
        break;
    }
    return false;
}

void MaterialRenderer::resolveStep()
{
    Steps& s = steps_;
    target_.resolveBand(s.resolvedBands, s.resolveBands);
    if (++s.resolvedBands >= s.resolveBands) s.phase = Steps::Phase::Overlay;
}

void MaterialRenderer::overlayStep()
{
    const Steps& st = steps_;
    const MaterialFrame& f = st.frame;
    const std::vector<glm::ivec4>& rects = st.rects;
    // The rules, the wipe line and the labels are drawn after the antialiasing, pixel-aligned: the edge
    // filter would soften the text, and blend neighbouring panes across their borders.
    target_.bindResolved();
    if (!f.wipe && rects.size() > 1) {
        // Thin dark rules between panes, so neighbouring backdrops do not run into each other.
        const int scale = labelScale(f.height);
        glEnable(GL_SCISSOR_TEST);
        glClearColor(0.01f, 0.01f, 0.01f, 1.0f);
        for (const glm::ivec4& r : rects)
            for (const glm::ivec4 rule :
                 {glm::ivec4(r.x, r.y, r.x > 0 ? scale : 0, r.w),
                  glm::ivec4(r.x, r.y + r.w - scale, r.y + r.w < f.height ? r.z : 0, scale)}) {
                const glm::ivec4 s = inTile(rule);
                if (rule.z <= 0 || s.z <= 0 || s.w <= 0) continue;
                glScissor(s.x, s.y, s.z, s.w);
                glClear(GL_COLOR_BUFFER_BIT);
            }
        glDisable(GL_SCISSOR_TEST);
        glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    }
    if (f.wipe) {
        // The split line, with a grip in its middle where the viewport lets it be dragged.
        const int scale = labelScale(f.height);
        const int lineX = wipeLineX(f.wipePosition, f.width);
        glEnable(GL_SCISSOR_TEST);
        glClearColor(2.0f, 2.0f, 2.0f, 1.0f);
        for (const glm::ivec4 r :
             {glm::ivec4(lineX - scale, 0, 2 * scale, f.height),
              glm::ivec4(lineX - 4 * scale, f.height / 2 - 20 * scale, 8 * scale, 40 * scale)}) {
            const glm::ivec4 s = inTile(r);
            if (s.z <= 0 || s.w <= 0) continue;
            glScissor(s.x, s.y, s.z, s.w);
            glClear(GL_COLOR_BUFFER_BIT);
        }
        glDisable(GL_SCISSOR_TEST);
        glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    }
    if (f.labels) labels_.draw(labelsOf(f, rects), st.tile, labelScale(f.height));

    // Shapes no pane used this frame (an edited tiling) are freed.
    for (auto it = shapes_.begin(); it != shapes_.end();) {
        if (it->second.used) {
            ++it;
            continue;
        }
        glDeleteVertexArrays(1, &it->second.vao);
        glDeleteBuffers(1, &it->second.vertices);
        glDeleteBuffers(1, &it->second.indices);
        it = shapes_.erase(it);
    }
    steps_.phase = Steps::Phase::Done;
}

void MaterialRenderer::release()
{
    materialProgram_.release();
    backgroundProgram_.release();
    target_.release();
    labels_.release();
    textures_.release();
    images_.clear();
    for (auto& [key, b] : shapes_) {
        glDeleteVertexArrays(1, &b.vao);
        glDeleteBuffers(1, &b.vertices);
        glDeleteBuffers(1, &b.indices);
    }
    shapes_.clear();
    for (GpuTexture* t : {&grey_, &flatNormal_, &flatHeight_}) releaseTexture(*t);
}

} // namespace strata::render
