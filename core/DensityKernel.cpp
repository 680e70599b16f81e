#include "DensityKernel.h"

#include <cmath>

namespace strata {
namespace glsl {
// The GLSL built-ins density.glsl uses.
using glm::clamp;
using glm::cos;
using glm::dot;
using glm::length;
using glm::sin;
inline float pow(float x, float y)
{
    return std::pow(x, y);
}

// density.glsl's functions become members, so they read u_density and strata_noise of this object.
struct DensityProgram {
    DensityUniforms u_density;
    const NoiseVolumes* noise;

    vec4 strata_noise(int volume, vec3 p) const { return noise->sample(volume, p); }

#include "density.glsl"
};
} // namespace glsl

struct DensityKernel::Impl {
    std::shared_ptr<const NoiseVolumes> noise;
    mutable glsl::DensityProgram program;
};

DensityKernel::DensityKernel(const DensitySettings& settings)
    : DensityKernel(makeDensityUniforms(settings), std::make_shared<NoiseVolumes>(uint32_t(settings.seed)))
{
}

DensityKernel::DensityKernel(const DensityUniforms& uniforms, std::shared_ptr<const NoiseVolumes> noise)
    : impl_(std::make_unique<Impl>(Impl{noise, glsl::DensityProgram{uniforms, noise.get()}}))
{
}

DensityKernel::~DensityKernel() = default;
DensityKernel::DensityKernel(const DensityKernel& o)
    : impl_(std::make_unique<Impl>(*o.impl_))
{
}
DensityKernel& DensityKernel::operator=(const DensityKernel& o)
{
    impl_ = std::make_unique<Impl>(*o.impl_);
    return *this;
}

float DensityKernel::operator()(glm::vec3 p) const
{
    return impl_->program.strata_density(p);
}
const DensityUniforms& DensityKernel::uniforms() const
{
    return impl_->program.u_density;
}
const NoiseVolumes& DensityKernel::noise() const
{
    return *impl_->noise;
}
std::shared_ptr<const NoiseVolumes> DensityKernel::sharedNoise() const
{
    return impl_->noise;
}

DensityUniforms makeDensityUniforms(const DensitySettings& s)
{
    DensityUniforms u{};
    u.preset = int(s.preset);
    u.pillarCount = int(std::min<size_t>(s.pillars.size(), STRATA_MAX_PILLARS));
    u.octaveCount = int(std::min<size_t>(s.octaves.size(), STRATA_MAX_OCTAVES));
    u.floorEnabled = s.floorEnabled ? 1 : 0;
    u.centreRadius = glm::vec4(s.centre, s.radius);
    u.majorRadius = s.majorRadius;
    u.minorRadius = s.minorRadius;
    u.channel = s.channel;
    u.edge = s.edge;
    u.edgeExponent = s.edgeExponent;
    u.helixRatio = s.helixRatio;
    u.helixTwist = s.helixTwist;
    u.shelf = s.shelf;
    u.shelfFrequency = s.shelfFrequency;
    u.groundHeight = s.groundHeight;
    u.groundStrength = s.groundStrength;
    u.floorHeight = s.floorHeight;
    u.floorStrength = s.floorStrength;
    u.epsilon = s.epsilon;
    for (int i = 0; i < u.pillarCount; ++i) {
        const Pillar& p = s.pillars[size_t(i)];
        u.pillars[i] = glm::vec4(p.x, p.z, p.strength, 0.0f);
    }
    // Warp octaves first, then density octaves, each in the project's order (the sums keep their order).
    int next = 0;
    for (const NoiseTarget target : {NoiseTarget::Warp, NoiseTarget::Density}) {
        for (int i = 0; i < u.octaveCount; ++i) {
            const NoiseOctave& o = s.octaves[size_t(i)];
            if (o.target != target) continue;
            u.octaves[next++] = glm::vec4(o.frequency, o.amplitude, float(o.volume), 0.0f);
        }
        if (target == NoiseTarget::Warp) u.warpOctaveCount = next;
    }
    return u;
}

} // namespace strata
