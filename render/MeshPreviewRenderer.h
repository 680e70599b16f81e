#pragma once
// Draws a terrain mesh with simple lighting and AO into the framebuffer it is given, with whatever GL
// context is current (a QOpenGLWidget's, or a headless EGL one). The foundation's renderer; the GPU
// terrain renderer replaces it.

#include "Mesh.h"
#include "ProjectSettings.h"
#include "ShaderProgram.h"

#include <glm/mat4x4.hpp>

#include <string>

namespace strata::render {

struct PreviewFrame {
    CameraSettings camera;
    LightSettings light;
    DebugView debug = DebugView::Shaded;
    int width = 1;
    int height = 1;
    GLuint framebuffer = 0;
};

class MeshPreviewRenderer {
public:
    ~MeshPreviewRenderer();

    // With a context current; false with error() set (version too old, shader failure).
    bool initialize();
    void upload(const Mesh& mesh);
    void render(const PreviewFrame& frame);
    // Frees every GL object; call with the same context current (QOpenGLWidget::aboutToBeDestroyed).
    void release();

    const std::string& error() const { return error_; }
    size_t triangleCount() const { return indexCount_ / 3; }

    static constexpr int kRequiredMajor = 4;
    static constexpr int kRequiredMinor = 3;

private:
    ShaderProgram meshProgram_;
    ShaderProgram backgroundProgram_;
    GLuint vao_ = 0, vertexBuffer_ = 0, indexBuffer_ = 0, emptyVao_ = 0;
    size_t indexCount_ = 0;
    std::string error_;
};

} // namespace strata::render
