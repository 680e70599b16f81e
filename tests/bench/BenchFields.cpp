#include "BenchFields.h"

#include "ScalarField.h"

#include "DensityEvaluation.h"
#include "Project.h"

#include <cmath>
#include <map>

namespace strata::bench {
namespace {

template <class F> ScalarField sample(glm::ivec3 n, glm::vec3 lo, glm::vec3 hi, F f)
{
    return sampleFunction(GridGeometry::spanning(n, lo, hi), f);
}

ScalarField build(const std::string& name)
{
    if (name == "sphere256")
        return sample(glm::ivec3(256), glm::vec3(-1), glm::vec3(1),
                      [](glm::vec3 p) { return 0.8f - std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z); });
    if (name == "gyroid256") {
        const float hi = 8.0f * float(M_PI);
        return sample(glm::ivec3(256), glm::vec3(0), glm::vec3(hi), [](glm::vec3 p) {
            return std::sin(p.x) * std::cos(p.y) + std::sin(p.y) * std::cos(p.z) +
                   std::sin(p.z) * std::cos(p.x);
        });
    }
    // cascades: the project defaults (DESIGN.md's coefficients) without noise octaves.
    Project p = Project::defaults();
    p.density.octaves.clear();
    ScalarField s;
    evaluateDensity(DensityKernel(p.density),
                    GridGeometry::spanning({144, 384, 144}, {-1.5f, -4.0f, -1.5f}, {1.5f, 4.0f, 1.5f}), s);
    return s;
}

} // namespace

const ScalarField& standardField(const std::string& name)
{
    static std::map<std::string, ScalarField> cache;
    auto it = cache.find(name);
    if (it == cache.end()) it = cache.emplace(name, build(name)).first;
    return it->second;
}

} // namespace strata::bench

namespace strata::bench {

RawField rawStandardField(const std::string& name)
{
    const ScalarField& f = standardField(name);
    const GridGeometry& g = f.geometry;
    return {f.values.data(),
            f.values.size(),
            {g.points.x, g.points.y, g.points.z},
            {g.origin.x, g.origin.y, g.origin.z},
            {g.spacing.x, g.spacing.y, g.spacing.z}};
}

} // namespace strata::bench
