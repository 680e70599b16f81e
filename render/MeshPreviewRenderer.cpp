#include "MeshPreviewRenderer.h"

#include "OrbitCamera.h"

#include <glm/gtc/type_ptr.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace strata::render {

MeshPreviewRenderer::~MeshPreviewRenderer() = default; // GL objects need release() with a context

bool MeshPreviewRenderer::initialize()
{
    error_.clear();
    const int major = epoxy_gl_version() / 10, minor = epoxy_gl_version() % 10;
    if (major * 10 + minor < kRequiredMajor * 10 + kRequiredMinor) {
        error_ = "Strata needs OpenGL " + std::to_string(kRequiredMajor) + "." +
                 std::to_string(kRequiredMinor) + " core; this context is OpenGL " + std::to_string(major) +
                 "." + std::to_string(minor) + " (" +
                 reinterpret_cast<const char*>(glGetString(GL_RENDERER)) + ")";
        return false;
    }
    if (!meshProgram_.build("mesh_preview.vert", "mesh_preview.frag")) {
        error_ = meshProgram_.error();
        return false;
    }
    if (!backgroundProgram_.build("background.vert", "background.frag")) {
        error_ = backgroundProgram_.error();
        return false;
    }
    glGenVertexArrays(1, &vao_);
    glGenVertexArrays(1, &emptyVao_);
    glGenBuffers(1, &vertexBuffer_);
    glGenBuffers(1, &indexBuffer_);
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vertexBuffer_);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indexBuffer_);
    constexpr GLsizei stride = 7 * sizeof(float);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(3 * sizeof(float)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(6 * sizeof(float)));
    glBindVertexArray(0);
    return true;
}

void MeshPreviewRenderer::upload(const Mesh& mesh)
{
    if (!vao_) return;
    std::vector<float> interleaved(mesh.vertexCount() * 7);
    for (size_t v = 0; v < mesh.vertexCount(); ++v) {
        float* o = &interleaved[v * 7];
        for (int a = 0; a < 3; ++a) o[a] = mesh.positions[v][a];
        for (int a = 0; a < 3; ++a) o[3 + a] = mesh.normals[v][a];
        o[6] = mesh.ao.empty() ? 1.0f : mesh.ao[v];
    }
    glBindBuffer(GL_ARRAY_BUFFER, vertexBuffer_);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(interleaved.size() * sizeof(float)), interleaved.data(),
                 GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indexBuffer_);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(mesh.indices.size() * sizeof(uint32_t)),
                 mesh.indices.data(), GL_STATIC_DRAW);
    indexCount_ = mesh.indices.size();
}

void MeshPreviewRenderer::render(const PreviewFrame& f)
{
    glBindFramebuffer(GL_FRAMEBUFFER, f.framebuffer);
    glViewport(0, 0, f.width, f.height);
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
    glClearColor(0.05f, 0.05f, 0.06f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (!meshProgram_.valid()) return;

    glDisable(GL_DEPTH_TEST);
    glUseProgram(backgroundProgram_.id());
    glBindVertexArray(emptyVao_);
    glDrawArrays(GL_TRIANGLES, 0, 3);

    if (indexCount_ == 0) return;
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE); // cut-open volumes show their inside at the grid boundary
    const float aspect = float(f.width) / float(std::max(f.height, 1));
    const float far = std::max(100.0f, f.camera.distance * 4.0f);
    const glm::mat4 vp =
        OrbitCamera::projection(f.camera, aspect, far * 1e-4f, far) * OrbitCamera::view(f.camera);
    const float az = glm::radians(f.light.azimuth), el = glm::radians(f.light.elevation);
    const glm::vec3 sun(std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az));
    const glm::vec3 eye = OrbitCamera::eye(f.camera);

    glUseProgram(meshProgram_.id());
    glUniformMatrix4fv(meshProgram_.uniform("u_viewProjection"), 1, GL_FALSE, glm::value_ptr(vp));
    glUniform3fv(meshProgram_.uniform("u_eye"), 1, glm::value_ptr(eye));
    glUniform3fv(meshProgram_.uniform("u_sunDirection"), 1, glm::value_ptr(sun));
    const glm::vec3 sunColour = f.light.colour * f.light.intensity * 0.6f;
    glUniform3fv(meshProgram_.uniform("u_sunColour"), 1, glm::value_ptr(sunColour));
    glUniform1i(meshProgram_.uniform("u_debugView"), int(f.debug));
    glUniform1f(meshProgram_.uniform("u_fogDensity"), 0.02f);
    glBindVertexArray(vao_);
    glDrawElements(GL_TRIANGLES, GLsizei(indexCount_), GL_UNSIGNED_INT, nullptr);
    glBindVertexArray(0);
    glUseProgram(0);
}

void MeshPreviewRenderer::release()
{
    meshProgram_.release();
    backgroundProgram_.release();
    if (vertexBuffer_) glDeleteBuffers(1, &vertexBuffer_);
    if (indexBuffer_) glDeleteBuffers(1, &indexBuffer_);
    if (vao_) glDeleteVertexArrays(1, &vao_);
    if (emptyVao_) glDeleteVertexArrays(1, &emptyVao_);
    vao_ = vertexBuffer_ = indexBuffer_ = emptyVao_ = 0;
    indexCount_ = 0;
}

} // namespace strata::render
