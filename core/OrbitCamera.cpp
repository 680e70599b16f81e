#include "OrbitCamera.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace strata {

glm::vec3 OrbitCamera::eye(const CameraSettings& c)
{
    const float yaw = glm::radians(c.yaw), pitch = glm::radians(c.pitch);
    const glm::vec3 dir(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
    return c.target + dir * c.distance;
}

glm::mat4 OrbitCamera::view(const CameraSettings& c)
{
    return glm::lookAt(eye(c), c.target, {0, 1, 0});
}

glm::mat4 OrbitCamera::projection(const CameraSettings& c, float aspect, float near, float far)
{
    return glm::perspective(glm::radians(c.fovY), aspect, near, far);
}

void OrbitCamera::orbit(CameraSettings& c, float dyaw, float dpitch)
{
    c.yaw = std::remainder(c.yaw + dyaw, 360.0f);
    c.pitch = std::clamp(c.pitch + dpitch, -89.0f, 89.0f);
}

void OrbitCamera::pan(CameraSettings& c, float dx, float dy, float viewportHeight)
{
    // One pixel moves the target by the world size of a pixel at the target's depth.
    const float worldPerPixel =
        2.0f * c.distance * std::tan(glm::radians(c.fovY) * 0.5f) / std::max(viewportHeight, 1.0f);
    const glm::mat4 v = view(c);
    const glm::vec3 right(v[0][0], v[1][0], v[2][0]);
    const glm::vec3 up(v[0][1], v[1][1], v[2][1]);
    c.target += (-dx * right + dy * up) * worldPerPixel;
}

void OrbitCamera::zoom(CameraSettings& c, float steps)
{
    // 10% per wheel step, as Blender does, so zooming feels the same at every distance.
    c.distance = std::clamp(c.distance * std::pow(0.9f, steps), 0.01f, 10000.0f);
}

void OrbitCamera::frame(CameraSettings& c, glm::vec3 lo, glm::vec3 hi, float aspect)
{
    c.target = (lo + hi) * 0.5f;
    const float radius = std::max(glm::length(hi - lo) * 0.5f, 1e-3f);
    const float halfFov = glm::radians(c.fovY) * 0.5f;
    const float halfFovX = std::atan(std::tan(halfFov) * aspect);
    c.distance = radius / std::sin(std::min(halfFov, halfFovX)) * 1.05f;
}

glm::vec3 sunDirection(const LightSettings& light)
{
    const float az = glm::radians(light.azimuth), el = glm::radians(light.elevation);
    return {std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az)};
}

} // namespace strata
