#pragma once
// Renders a terrain mesh at any size into memory, with the GL context current on this thread (headless
// EGL for `strata render`). Images larger than the driver's limits are drawn in tiles that join exactly.

#include "Mesh.h"
#include "MeshPreviewRenderer.h"
#include "Project.h"
#include "RenderedImage.h"

#include <string>

namespace strata::render {

// An empty string on success, otherwise what went wrong. `colour` gives the display/view transforms
// (nullptr: the built-in sRGB curve); a project display/view the config lacks is reported in `warning`.
std::string renderImage(const Project& project, const Mesh& mesh, int width, int height, RenderedImage& out,
                        int maxTile = 4096, std::shared_ptr<const ColourConfig> colour = nullptr,
                        std::string* warning = nullptr);

} // namespace strata::render
