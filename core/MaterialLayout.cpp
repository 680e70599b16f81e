#include "MaterialLayout.h"

namespace strata {

std::vector<glm::ivec4> materialPaneRects(int paneCount, int width, int height, bool wipe)
{
    std::vector<glm::ivec4> rects;
    if (paneCount < 1) return rects;
    if (wipe && paneCount >= 2) return {glm::ivec4(0, 0, width, height), glm::ivec4(0, 0, width, height)};
    const bool grid = paneCount == 4 && width * 2 < height * 5;
    const int columns = grid ? 2 : paneCount, rows = grid ? 2 : 1;
    // Edges at rounded fractions, so neighbours share an edge and the view is covered exactly.
    auto edge = [](int i, int n, int size) { return int((long long)i * size / n); };
    for (int k = 0; k < paneCount; ++k) {
        const int c = k % columns, r = k / columns;
        const int x0 = edge(c, columns, width), x1 = edge(c + 1, columns, width);
        // Rows from the top down, in y-up pixels.
        const int y1 = height - edge(r, rows, height), y0 = height - edge(r + 1, rows, height);
        rects.emplace_back(x0, y0, x1 - x0, y1 - y0);
    }
    return rects;
}

} // namespace strata
