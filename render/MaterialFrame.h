#pragma once
// What one material-view frame shows, GL-free: the panes, their shared camera and light, the wipe.

#include "FrameQuality.h"
#include "Project.h"
#include "ProjectSettings.h"

#include <glm/vec4.hpp>

#include <vector>

namespace strata::render {

struct MaterialFrame {
    std::vector<MaterialPane> panes;
    CameraSettings camera;
    LightSettings light;
    bool wipe = false;
    float wipePosition = 0.5f;
    bool labels = true;
    FrameQuality quality; // its samples and layer cap; the caller sizes the frame by its scale
    int width = 1; // the whole image
    int height = 1;
    glm::ivec4 tile{0, 0, 0, 0}; // the part drawn (x, y, w, h, y up); the whole image when w is 0
};

MaterialFrame materialFrame(const Project& project, int width, int height);

// Pixels of the labels' font per atlas pixel at an image height: 1 up to 1000 pixels, then more.
int labelScale(int imageHeight);

} // namespace strata::render
