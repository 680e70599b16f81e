#pragma once
// Where the material view's panes go in a view of a given size (pixels, y up, as GL viewports). Shared by
// the renderer and the viewport's mouse handling (which pane is under the cursor, the wipe line).

#include <glm/vec4.hpp>

#include <vector>

namespace strata {

// Side by side, except four panes on a view less than 2.5:1 wide, which go two by two (first row on
// top). With `wipe` there are two panes, both over the whole view. Integer rects that tile the view.
std::vector<glm::ivec4> materialPaneRects(int paneCount, int width, int height, bool wipe);

// The wipe line's x in pixels for a position 0..1.
inline int wipeLineX(float position, int width)
{
    return int(position * float(width) + 0.5f);
}

} // namespace strata
