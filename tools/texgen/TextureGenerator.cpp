// strata_texgen: makes the bundled texture sets (resources/textures), so they can be regenerated and are
// ours. Each set is an albedo (8-bit sRGB PNG), a height (16-bit PNG, 1 = top) and a tangent-space
// normal map (8-bit PNG, OpenGL convention: +Y towards the top of the image) derived from the height by
// central differences, so parallax and lighting agree.
//
// Usage: strata_texgen OUTPUT_DIR [SIZE]

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace {

// A tileable value-noise fBm from an integer hash; `period` lattice cells per image side.
float hash(int x, int y, int seed)
{
    uint32_t h = uint32_t(x) * 374761393u + uint32_t(y) * 668265263u + uint32_t(seed) * 2246822519u;
    h = (h ^ (h >> 13)) * 1274126177u;
    return float((h ^ (h >> 16)) & 0xFFFFFF) / float(0xFFFFFF);
}

float valueNoise(float u, float v, int period, int seed)
{
    const float x = u * float(period), y = v * float(period);
    const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
    const float tx = x - float(x0), ty = y - float(y0);
    auto at = [&](int i, int j) {
        return hash(((i % period) + period) % period, ((j % period) + period) % period, seed);
    };
    const float sx = tx * tx * (3 - 2 * tx), sy = ty * ty * (3 - 2 * ty);
    const float a = at(x0, y0) + (at(x0 + 1, y0) - at(x0, y0)) * sx;
    const float b = at(x0, y0 + 1) + (at(x0 + 1, y0 + 1) - at(x0, y0 + 1)) * sx;
    return a + (b - a) * sy;
}

float fbm(float u, float v, int period, int octaves, int seed)
{
    float sum = 0, amplitude = 0.5f, norm = 0;
    for (int o = 0; o < octaves; ++o) {
        sum += amplitude * valueNoise(u, v, period << o, seed + o);
        norm += amplitude;
        amplitude *= 0.5f;
    }
    return sum / norm;
}

struct Set {
    std::string name;
    std::function<float(float, float)> height;               // 0..1
    std::function<void(float, float, float, float*)> albedo; // sRGB-encoded 0..1
    float bumpiness;                                         // height units per texture width
};

// Running bond: 4 bricks a row, 8 rows, every other row shifted by half a brick. `edge` is 0 in the
// mortar and 1 on the brick face, with a bevel between.
struct Brick {
    int column, row;
    float edge;
};

Brick brickAt(float u, float v)
{
    const float rowF = v * 8.0f;
    const int row = int(rowF);
    const float colF = u * 4.0f + float(row % 2) * 0.5f;
    const float fu = colF - std::floor(colF), fv = rowF - float(row);
    const float mortar = 0.06f;
    const float edge =
        std::min({fu / mortar, (1 - fu) / mortar, fv / (mortar * 2), (1 - fv) / (mortar * 2), 1.0f});
    return {int(std::floor(colF)) % 4, row, std::clamp(edge - 0.35f, 0.0f, 0.65f) / 0.65f};
}

float brickHeight(float u, float v)
{
    const float bevel = brickAt(u, v).edge;
    return 0.15f + 0.75f * std::sqrt(bevel) + 0.1f * fbm(u, v, 16, 4, 3) * bevel;
}

void brickAlbedo(float u, float v, float, float* rgb)
{
    const Brick b = brickAt(u, v);
    if (b.edge <= 0.0f) {
        rgb[0] = rgb[1] = rgb[2] = 0.55f + 0.1f * fbm(u, v, 32, 3, 9);
        return;
    }
    const float tint = hash(b.column, b.row, 7) * 0.25f;
    const float grain = 0.85f + 0.3f * fbm(u, v, 32, 4, 11);
    // Fired clay, sRGB-encoded: a muted red-brown, each brick a little lighter or darker than its
    // neighbours (brighter and more orange read as salmon under the studio's sun).
    rgb[0] = (0.46f + tint * 0.8f) * grain;
    rgb[1] = (0.22f + tint * 0.35f) * grain;
    rgb[2] = (0.16f + tint * 0.25f) * grain;
}

} // namespace

int main(int argc, char** argv)
{
    if (argc < 2) {
        std::fprintf(stderr, "usage: strata_texgen OUTPUT_DIR [SIZE]\n");
        return 2;
    }
    const std::string dir = argv[1];
    const int size = argc > 2 ? std::atoi(argv[2]) : 512;
    const std::vector<Set> sets = {
        {"brick", brickHeight, brickAlbedo, 0.04f},
        {"rock",
         [](float u, float v) {
             const float r = 1 - std::abs(2 * fbm(u, v, 6, 6, 21) - 1);
             return r * r;
         },
         [](float u, float v, float h, float* rgb) {
             const float g = 0.35f + 0.35f * h + 0.1f * fbm(u, v, 24, 3, 23);
             rgb[0] = g * 1.05f, rgb[1] = g * 0.97f, rgb[2] = g * 0.88f;
         },
         0.06f},
        {"moss", [](float u, float v) { return fbm(u, v, 12, 5, 31); },
         [](float u, float v, float h, float* rgb) {
             const float t = fbm(u, v, 20, 3, 33);
             // Olive, sRGB-encoded: moss on rock is a muted yellow-green (pure greens read as paint).
             rgb[0] = 0.25f + 0.10f * h * t, rgb[1] = 0.31f + 0.14f * h, rgb[2] = 0.14f + 0.04f * t;
         },
         0.03f},
        {"sand",
         [](float u, float v) {
             return 0.5f + 0.35f * std::sin(2 * float(M_PI) * (6 * u + 0.8f * fbm(u, v, 4, 3, 41))) * 0.5f +
                    0.3f * fbm(u, v, 32, 3, 43);
         },
         [](float u, float v, float h, float* rgb) {
             const float g = 0.75f + 0.15f * h + 0.05f * fbm(u, v, 64, 2, 45);
             rgb[0] = g * 0.93f, rgb[1] = g * 0.82f, rgb[2] = g * 0.62f;
         },
         0.015f},
    };
    for (const Set& s : sets) {
        std::vector<float> height(size_t(size) * size_t(size));
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x)
                height[size_t(y * size + x)] =
                    std::clamp(s.height((x + 0.5f) / size, (y + 0.5f) / size), 0.0f, 1.0f);
        std::vector<uint16_t> h16(height.size());
        std::vector<uint8_t> albedo(height.size() * 3), normal(height.size() * 3);
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                const size_t i = size_t(y * size + x);
                h16[i] = uint16_t(std::lround(height[i] * 65535.0f));
                float rgb[3];
                s.albedo((x + 0.5f) / size, (y + 0.5f) / size, height[i], rgb);
                for (int c = 0; c < 3; ++c)
                    albedo[i * 3 + c] = uint8_t(std::lround(std::clamp(rgb[c], 0.0f, 1.0f) * 255.0f));
                // Slopes in height units per texel (tileable wrap), scaled to texture-width units.
                auto hAt = [&](int xx, int yy) {
                    return height[size_t(((yy + size) % size) * size + (xx + size) % size)];
                };
                const float scale = s.bumpiness * float(size) / 2.0f;
                const float dx = (hAt(x + 1, y) - hAt(x - 1, y)) * scale;
                const float dyDown = (hAt(x, y + 1) - hAt(x, y - 1)) * scale;
                // +Y towards the top of the image: d/dup = -d/ddown.
                float n[3] = {-dx, dyDown, 1.0f};
                const float len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
                for (int c = 0; c < 3; ++c)
                    normal[i * 3 + c] = uint8_t(std::lround((n[c] / len * 0.5f + 0.5f) * 255.0f));
            }
        auto write = [&](const std::string& suffix, int channels, OIIO::TypeDesc type, const void* data) {
            const std::string path = dir + "/" + s.name + "_" + suffix + ".png";
            auto out = OIIO::ImageOutput::create(path);
            OIIO::ImageSpec spec(size, size, channels, type);
            spec.attribute("Software", "strata_texgen");
            if (!out || !out->open(path, spec) || !out->write_image(type, data) || !out->close()) {
                std::fprintf(stderr, "strata_texgen: cannot write %s: %s\n", path.c_str(),
                             OIIO::geterror().c_str());
                std::exit(1);
            }
        };
        write("albedo", 3, OIIO::TypeDesc::UINT8, albedo.data());
        write("height", 1, OIIO::TypeDesc::UINT16, h16.data());
        write("normal", 3, OIIO::TypeDesc::UINT8, normal.data());
        std::printf("%s/%s_{albedo,height,normal}.png (%dx%d)\n", dir.c_str(), s.name.c_str(), size, size);
    }
    return 0;
}
