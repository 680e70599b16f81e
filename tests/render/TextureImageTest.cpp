// Texture loading: formats, precision, colour conversion, and every kind of bad file.

#include "TextureImage.h"
#include "ColourConfig.h"

#include <QFile>
#include <QTemporaryDir>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <set>

namespace strata::render {
namespace {

const QString kTextures = QStringLiteral(STRATA_SOURCE_DIR "/resources/textures/");

void writeBytes(const QString& path, const QByteArray& bytes)
{
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(bytes);
}

QByteArray readBytes(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

TEST(TextureImage, BundledSetsLoadWithFullPrecisionHeights)
{
    const auto colour = ColourConfig::bundled();
    for (const char* set : {"brick", "rock", "moss", "sand"}) {
        for (const char* slot : {"albedo", "normal", "height"}) {
            QString error;
            const auto t = loadTexture(
                kTextures + QStringLiteral("%1_%2.png").arg(QLatin1String(set), QLatin1String(slot)),
                slot == std::string("albedo") ? "sRGB - Texture" : "Raw", *colour, error);
            ASSERT_TRUE(t) << error.toStdString();
            EXPECT_EQ(t->width, 512);
            EXPECT_FALSE(t->placeholder);
        }
        QString error;
        const auto h = loadTexture(kTextures + QStringLiteral("%1_height.png").arg(QLatin1String(set)), "Raw",
                                   *colour, error);
        ASSERT_TRUE(h);
        EXPECT_EQ(h->sourceBits, 16);
        std::set<float> levels(h->pixels.begin(), h->pixels.end());
        EXPECT_GT(levels.size(), 1000u) << set << ": a 16-bit height must not be squashed to 256 levels";
    }
}

TEST(TextureImage, BundledNormalsAreDerivedFromTheHeights)
{
    // Recompute the brick normal from its height as the generator documents it and compare (8-bit
    // normals: within 2/255 per component, apart from rounding at a few steep mortar texels).
    const auto colour = ColourConfig::bundled();
    QString error;
    const auto h = loadTexture(kTextures + "brick_height.png", "Raw", *colour, error);
    const auto n = loadTexture(kTextures + "brick_normal.png", "Raw", *colour, error);
    ASSERT_TRUE(h && n);
    const int size = h->width;
    const float scale = 0.04f * float(size) / 2.0f; // the brick set's bumpiness
    auto at = [&](int x, int y) { return h->pixels[size_t(((y + size) % size) * size + (x + size) % size)]; };
    int bad = 0;
    for (int y = 0; y < size; y += 3)
        for (int x = 0; x < size; x += 3) {
            float e[3] = {-(at(x + 1, y) - at(x - 1, y)) * scale, (at(x, y + 1) - at(x, y - 1)) * scale,
                          1.0f};
            const float len = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
            for (int c = 0; c < 3; ++c) {
                const float stored = n->pixels[size_t((y * size + x) * 3 + c)] * 2.0f - 1.0f;
                if (std::abs(stored - e[c] / len) > 4.0f / 255.0f) ++bad;
            }
        }
    EXPECT_LT(bad, 50);
}

TEST(TextureImage, EmbeddedTexturesLoadFromTheBinary)
{
    ASSERT_TRUE(QFile::exists(":/textures/moss_albedo.png"));
    QString error;
    const auto t =
        loadTexture(":/textures/moss_albedo.png", "sRGB - Texture", *ColourConfig::bundled(), error);
    ASSERT_TRUE(t) << error.toStdString();
    EXPECT_EQ(t->width, 512);
}

TEST(TextureImage, EveryAllowedFormatAndDepthLoads)
{
    QTemporaryDir dir;
    struct Case {
        const char* name;
        OIIO::TypeDesc type;
        int bits;
    };
    const Case cases[] = {{"h8.png", OIIO::TypeDesc::UINT8, 8},   {"h16.png", OIIO::TypeDesc::UINT16, 16},
                          {"h.jpg", OIIO::TypeDesc::UINT8, 8},    {"h16.tif", OIIO::TypeDesc::UINT16, 16},
                          {"h32.tif", OIIO::TypeDesc::FLOAT, 32}, {"h16.exr", OIIO::TypeDesc::HALF, 16},
                          {"h32.exr", OIIO::TypeDesc::FLOAT, 32}, {"h8.tga", OIIO::TypeDesc::UINT8, 8}};
    std::vector<float> ramp(64 * 64);
    for (size_t i = 0; i < ramp.size(); ++i) ramp[i] = float(i % 64) / 63.0f;
    for (const Case& c : cases) {
        const std::string path = dir.filePath(QLatin1String(c.name)).toStdString();
        auto out = OIIO::ImageOutput::create(path);
        ASSERT_TRUE(out) << c.name;
        ASSERT_TRUE(out->open(path, OIIO::ImageSpec(64, 64, 1, c.type))) << c.name;
        ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, ramp.data())) << c.name;
        out->close();
        QString error;
        const auto t = loadTexture(QString::fromStdString(path), "Raw", *ColourConfig::bundled(), error);
        ASSERT_TRUE(t) << c.name << ": " << error.toStdString();
        EXPECT_EQ(t->sourceBits, c.bits) << c.name;
        EXPECT_EQ(t->channels, 1) << c.name;
        // JPEG is lossy; the others hold the ramp to their precision.
        const float tolerance = std::string(c.name).find(".jpg") != std::string::npos ? 0.05f : 1.0f / 255.0f;
        EXPECT_NEAR(t->pixels[40], ramp[40], tolerance) << c.name;
    }
}

TEST(TextureImage, AlbedoConvertsFromSrgbToSceneLinear)
{
    QTemporaryDir dir;
    const QString path = dir.filePath("grey.png");
    auto out = OIIO::ImageOutput::create(path.toStdString());
    ASSERT_TRUE(out);
    OIIO::ImageSpec spec(2, 2, 3, OIIO::TypeDesc::UINT8);
    ASSERT_TRUE(out->open(path.toStdString(), spec));
    const std::vector<uint8_t> px(12, 128);
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, px.data()));
    out->close();
    QString error;
    const auto srgb = loadTexture(path, "sRGB - Texture", *ColourConfig::bundled(), error);
    ASSERT_TRUE(srgb) << error.toStdString();
    EXPECT_NEAR(srgb->pixels[0], 0.2158f, 1e-3f) << "sRGB 128/255 is 0.216 linear";
    const auto raw = loadTexture(path, "Raw", *ColourConfig::bundled(), error);
    EXPECT_NEAR(raw->pixels[0], 128.0f / 255.0f, 1e-6f) << "data is not converted";
    EXPECT_FALSE(loadTexture(path, "Not A Space", *ColourConfig::bundled(), error));
    EXPECT_TRUE(error.contains("colour space \"Not A Space\" is not in the bundled OCIO config"))
        << error.toStdString();
}

TEST(TextureImage, BadFilesAreRefusedWithTheFileNamed)
{
    QTemporaryDir dir;
    const auto colour = ColourConfig::bundled();
    QString error;

    EXPECT_FALSE(loadTexture(dir.filePath("none.png"), "Raw", *colour, error));
    EXPECT_TRUE(error.contains("none.png: file not found"));

    writeBytes(dir.filePath("picture.bmp"), "BM....");
    EXPECT_FALSE(loadTexture(dir.filePath("picture.bmp"), "Raw", *colour, error));
    EXPECT_TRUE(error.contains(".bmp is not a texture format"));

    writeBytes(dir.filePath("garbage.png"), "this is not an image at all");
    EXPECT_FALSE(loadTexture(dir.filePath("garbage.png"), "Raw", *colour, error));
    EXPECT_TRUE(error.contains("garbage.png: cannot read")) << error.toStdString();

    // Truncated files: the header reads, the pixels do not (JPEG and TIFF report it only in geterror()).
    const QByteArray png = readBytes(kTextures + "rock_albedo.png");
    writeBytes(dir.filePath("cut.png"), png.left(png.size() / 3));
    EXPECT_FALSE(loadTexture(dir.filePath("cut.png"), "Raw", *colour, error));
    EXPECT_TRUE(error.contains("cut.png")) << error.toStdString();
    for (const char* ext : {"jpg", "tif"}) {
        const QString full = dir.filePath(QStringLiteral("full.%1").arg(QLatin1String(ext)));
        auto out = OIIO::ImageOutput::create(full.toStdString());
        OIIO::ImageSpec spec(256, 256, 3, OIIO::TypeDesc::UINT8);
        std::vector<uint8_t> px(256 * 256 * 3);
        for (size_t i = 0; i < px.size(); ++i) px[i] = uint8_t((i * 7919) % 251);
        ASSERT_TRUE(out && out->open(full.toStdString(), spec) &&
                    out->write_image(OIIO::TypeDesc::UINT8, px.data()));
        out->close();
        const QByteArray bytes = readBytes(full);
        const QString cut = dir.filePath(QStringLiteral("cut.%1").arg(QLatin1String(ext)));
        writeBytes(cut, bytes.left(bytes.size() / 2));
        EXPECT_FALSE(loadTexture(cut, "Raw", *colour, error)) << ext << " read 'successfully' when truncated";
        EXPECT_TRUE(error.contains(cut)) << error.toStdString();
    }

    // A TGA header claiming 20000 x 20000 pixels is refused before anything is decoded.
    QByteArray tga(18, '\0');
    tga[2] = 2; // uncompressed true-colour
    tga[12] = char(20000 & 0xFF);
    tga[13] = char(20000 >> 8);
    tga[14] = char(20000 & 0xFF);
    tga[15] = char(20000 >> 8);
    tga[16] = 24;
    writeBytes(dir.filePath("huge.tga"), tga + QByteArray(64, '\0'));
    EXPECT_FALSE(loadTexture(dir.filePath("huge.tga"), "Raw", *colour, error));
    EXPECT_TRUE(error.contains("claims 20000 x 20000 pixels")) << error.toStdString();
}

TEST(TextureImage, TheCacheGivesPlaceholdersAndRereadsChangedFiles)
{
    QTemporaryDir dir;
    TextureCache cache(ColourConfig::bundled());
    QString warning;
    const auto missing = cache.get(dir.filePath("gone.png"), "Raw", 3, warning);
    EXPECT_TRUE(missing->placeholder);
    EXPECT_TRUE(warning.contains("gone.png"));

    const QString path = dir.filePath("h.png");
    QFile::copy(kTextures + "sand_height.png", path);
    warning.clear();
    const auto first = cache.get(path, "Raw", 1, warning);
    EXPECT_TRUE(warning.isEmpty());
    EXPECT_EQ(cache.get(path, "Raw", 1, warning), first) << "cached";
    // A newer file is read again.
    QFile::remove(path);
    QFile::copy(kTextures + "rock_height.png", path);
    std::filesystem::last_write_time(
        path.toStdString(), std::filesystem::last_write_time(path.toStdString()) + std::chrono::seconds(5));
    const auto second = cache.get(path, "Raw", 1, warning);
    EXPECT_NE(second, first);
    EXPECT_NE(second->pixels, first->pixels);
}

TEST(TextureImage, BundledResourceImagesAreReadOnceAndPeekedWithoutReading)
{
    // Qt resources have no file time: the cache must still hand back what it read (the studio's bundled
    // project would otherwise decode its images again on the GUI thread at every pick).
    TextureCache cache(ColourConfig::bundled());
    const QString path = QStringLiteral(":/textures/rock_height.png");
    EXPECT_EQ(cache.peek(path, "Raw"), nullptr);
    QString warning;
    const auto first = cache.get(path, "Raw", 1, warning);
    ASSERT_TRUE(first);
    EXPECT_FALSE(first->placeholder) << warning.toStdString();
    EXPECT_EQ(cache.get(path, "Raw", 1, warning), first);
    EXPECT_EQ(cache.peek(path, "Raw"), first);
    EXPECT_EQ(cache.peek(path, "sRGB - Texture"), nullptr); // another colour space is another image
}

} // namespace
} // namespace strata::render

#include "HeadlessGlContext.h"
#include "TextureUpload.h"

namespace strata::render {
namespace {

TEST(TextureUpload, HeightsKeepFullPrecisionWithMipmapsAndTheTopRowAtVOne)
{
    unsetenv("DISPLAY");
    HeadlessGlContext gl;
    ASSERT_TRUE(gl.create()) << gl.error();
    QString error;
    const auto h = loadTexture(kTextures + "rock_height.png", "Raw", *ColourConfig::bundled(), error);
    ASSERT_TRUE(h);
    GpuTexture t = uploadTexture(*h);
    EXPECT_EQ(t.levels, 10) << "512 down to 1";
    std::vector<float> back(size_t(h->width) * size_t(h->height));
    glBindTexture(GL_TEXTURE_2D, t.id);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RED, GL_FLOAT, back.data());
    // GL's first row is v = 0, the image's bottom row.
    for (int x = 0; x < h->width; x += 17) {
        EXPECT_EQ(back[size_t(x)], h->pixels[size_t((h->height - 1) * h->width + x)]);
        EXPECT_EQ(back[size_t((h->height - 1) * h->width + x)], h->pixels[size_t(x)]);
    }
    GLint w1 = 0;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 1, GL_TEXTURE_WIDTH, &w1);
    EXPECT_EQ(w1, 256);
    releaseTexture(t);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

} // namespace
} // namespace strata::render
