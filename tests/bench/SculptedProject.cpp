#include "SculptedProject.h"

#include "DensityEvaluation.h"
#include "DensityKernel.h"
#include "DensitySimdKernel.h"
#include "ProjectFile.h"
#include "SculptBrush.h"

#include <cmath>
#include <random>

namespace strata::bench {

// The default project as JSON, without (0) or with (1) 1,000 strokes of 4 dabs each on the rock's
// surface (as an artist lays them: found from outside towards a pillar's axis), alternately
// adding and carving.
const QByteArray& defaultProjectBytes(bool withStrokes)
{
    static const QByteArray plain = projectToBytes(Project::defaults(), QString());
    static const QByteArray strokes = [] {
        Project p = Project::defaults();
        const DensityKernel kernel(p.density);
        const DensitySimdKernel simd(kernel);
        SculptLayer layer(SculptLattice::ofGrid(GridGeometry::fromSettings(p.grid)));
        std::mt19937 random(15);
        std::uniform_real_distribution<float> angle(0.0f, 6.2831853f), height(-3.5f, 3.5f), step(-0.15f, 0.15f);
        const DensityOnGrid onGrid = [&](const GridGeometry& g, ScalarField& out) { evaluateDensity(simd, g, out); };
        auto onSurface = [&](glm::vec3 inside, glm::vec3 outside) {
            for (int i = 0; i < 30; ++i) {
                const glm::vec3 m = 0.5f * (inside + outside);
                (kernel(m) > 0.0f ? inside : outside) = m;
            }
            return inside;
        };
        std::uniform_int_distribution<size_t> pillar(0, p.density.pillars.size() - 1);
        for (int s = 0, tries = 0; s < 1000 && tries < 100000; ++tries) {
            const float a = angle(random), y = height(random);
            const Pillar& column = p.density.pillars[pillar(random)];
            const glm::vec3 axis(column.x, y, column.z);
            const glm::vec3 far = axis + glm::vec3(2.0f * std::cos(a), 0.0f, 2.0f * std::sin(a));
            if (!(kernel(axis) > 0.0f)) continue; // the pillar is not rock at this height
            glm::vec3 c = onSurface(axis, far);
            const SculptTool tool = s % 2 ? SculptTool::Carve : SculptTool::Add;
            for (int d = 0; d < 4; ++d) {
                applyDab(layer, {tool, 0.3f, 0.4f, 0.5f}, {c}, onGrid);
                c += glm::vec3(step(random), step(random), step(random));
            }
            ++s;
        }
        p.sculpt = SculptEdits::of(std::move(layer));
        return projectToBytes(p, QString());
    }();
    return withStrokes ? strokes : plain;
}

} // namespace strata::bench
