#pragma once
// The orbit camera shared by every view: a target, yaw and pitch about it, a distance. The matrices are
// right-handed, y up, OpenGL clip space.

#include "ProjectSettings.h"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace strata {

struct OrbitCamera {
    static glm::vec3 eye(const CameraSettings& c);
    static glm::mat4 view(const CameraSettings& c);
    static glm::mat4 projection(const CameraSettings& c, float aspect, float near, float far);

    // Interactions, in the units a mouse gives: degrees, pixels of a viewport `height` pixels tall, steps.
    static void orbit(CameraSettings& c, float dyawDegrees, float dpitchDegrees);
    static void pan(CameraSettings& c, float dxPixels, float dyPixels, float viewportHeight);
    static void zoom(CameraSettings& c, float wheelSteps);
    // Targets the centre of a bounding box and backs off until the whole box is in view.
    static void frame(CameraSettings& c, glm::vec3 lo, glm::vec3 hi, float aspect);
};

// The unit vector towards the sun of a light's azimuth and elevation (every view lights with it).
glm::vec3 sunDirection(const LightSettings& light);

} // namespace strata
