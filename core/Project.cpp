#include "Project.h"

#include "ParamTable.h"

namespace strata {

Project Project::defaults()
{
    Project p;
    applyDefaults(projectParams(), p);
    // The seed report's four pillars (section 2.4), at full strength.
    const float positions[4][2] = {{0.4f, -0.8f}, {0.4f, 1.0f}, {-0.8f, -0.4f}, {-0.4f, 1.0f}};
    for (const auto& xz : positions) {
        Pillar pillar;
        applyDefaults(pillarFields(), pillar);
        pillar.x = xz[0];
        pillar.z = xz[1];
        p.density.pillars.push_back(pillar);
    }
    // A gentle domain warp that bends the pillars, then rock detail at three scales.
    struct Row { int volume; float frequency, amplitude; NoiseTarget target; };
    const Row octaves[] = {{0, 0.23f, 0.30f, NoiseTarget::Warp},
                           {1, 0.61f, 0.08f, NoiseTarget::Warp},
                           {2, 1.53f, 0.60f, NoiseTarget::Density},
                           {3, 3.17f, 0.30f, NoiseTarget::Density},
                           {0, 6.29f, 0.15f, NoiseTarget::Density}};
    for (const Row& r : octaves) p.density.octaves.push_back({r.volume, r.frequency, r.amplitude, r.target, {}});
    return p;
}

} // namespace strata
