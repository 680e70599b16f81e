#include "ScalarField.h"

#include <glm/common.hpp>

namespace strata {

GridGeometry GridGeometry::spanning(glm::ivec3 points, glm::vec3 lo, glm::vec3 hi)
{
    GridGeometry g;
    g.points = points;
    g.origin = lo;
    g.spacing = (hi - lo) / glm::vec3(glm::max(points - 1, glm::ivec3(1)));
    return g;
}

GridGeometry GridGeometry::fromSettings(const GridSettings& s)
{
    const glm::ivec3 cells = glm::ivec3(s.blocksX, s.blocksY, s.blocksZ) * s.voxelsPerBlock;
    return spanning(cells + 1, s.boundsMin, s.boundsMax);
}

} // namespace strata
