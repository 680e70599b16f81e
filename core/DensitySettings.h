#pragma once
// The editable state of the density model. Members are only value-initialised: defaults, ranges and
// meanings live in ParamTable.cpp (the one table; Project::defaults() applies it); the formula that
// reads them lives in shaders/density.glsl.

#include <QJsonObject>
#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

namespace strata {

enum class DensityPreset : int { Sphere = 0, Torus = 1, Cascades = 2, Terrain = 3 };

enum class NoiseTarget : int { Warp = 0, Density = 1 };

struct Pillar {
    float x{};
    float z{};
    float strength{};
    QJsonObject extra; // keys this version does not know, kept on save
    bool operator==(const Pillar&) const = default;
};

struct NoiseOctave {
    int volume{};
    float frequency{};
    float amplitude{};
    NoiseTarget target{};
    QJsonObject extra;
    bool operator==(const NoiseOctave&) const = default;
};

struct DensitySettings {
    DensityPreset preset{};
    int seed{};
    float epsilon{};
    glm::vec3 centre{};
    float radius{};
    float majorRadius{};
    float minorRadius{};
    float channel{};
    float edge{};
    float edgeExponent{};
    float helixRatio{};
    float helixTwist{};
    float shelf{};
    float shelfFrequency{};
    float groundHeight{};
    float groundStrength{};
    bool floorEnabled{};
    float floorHeight{};
    float floorStrength{};
    std::vector<Pillar> pillars;
    std::vector<NoiseOctave> octaves;
    bool operator==(const DensitySettings&) const = default;
};

} // namespace strata
