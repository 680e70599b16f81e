// The studio's texture loader thread, without a window: it must let the studio exit (Ctrl+Q) at once,
// even in the middle of decoding a huge image (issue 19: the window closed and the process never did).

#include "TextureLoader.h"

#include <OpenImageIO/imageio.h>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <chrono>
#include <iostream>
#include <thread>

namespace strata::ui {
namespace {

// 16384 x 8192 grey pixels: 130 KB of PNG, a second or more of inflating; written a row at a time.
void writeHugeGrey(const QString& path)
{
    auto out = OIIO::ImageOutput::create(path.toStdString());
    ASSERT_TRUE(out);
    OIIO::ImageSpec spec(16384, 8192, 1, OIIO::TypeDesc::UINT8);
    spec.attribute("png:compressionLevel", 1);
    ASSERT_TRUE(out->open(path.toStdString(), spec));
    const std::vector<unsigned char> row(16384, 128);
    for (int y = 0; y < 8192; ++y) ASSERT_TRUE(out->write_scanline(y, 0, OIIO::TypeDesc::UINT8, row.data()));
    ASSERT_TRUE(out->close());
}

TEST(TextureLoader, ClosingInTheMiddleOfAHugeDecodeReturnsAtOnce)
{
    int argc = 1;
    char name[] = "strata_ui_tests";
    char* argv[] = {name, nullptr};
    QCoreApplication app(argc, argv);
    QTemporaryDir dir;
    const QString big = dir.filePath("big.png");
    writeHugeGrey(big);
    // Kept at 64 a side, so the test holds no large image; the decode still reads every row.
    render::TextureBudget budget;
    budget.maxSide = 64;
    auto cache = std::make_shared<render::TextureCache>(render::ColourConfig::bundled(), budget);
    TextureSet set;
    set.name = "huge";
    set.albedo = set.normal = set.height = big;
    set.albedoColourSpace = set.normalColourSpace = set.heightColourSpace = "Raw";

    // How long the decode takes when nobody waits: what closing used to cost.
    QElapsedTimer whole;
    whole.start();
    {
        render::TextureCache timing(render::ColourConfig::bundled(), budget);
        QString warning;
        ASSERT_FALSE(timing.get(big, "Raw", 1, warning)->placeholder) << warning.toStdString();
    }
    const qint64 decodeMs = whole.elapsed();

    auto loader = std::make_unique<TextureLoader>(cache);
    loader->request({set});
    std::this_thread::sleep_for(std::chrono::milliseconds(200)); // well into the decode
    QElapsedTimer closing;
    closing.start();
    loader.reset();
    const qint64 closeMs = closing.elapsed();
    std::cout << "closing took " << closeMs << " ms; the whole decode takes " << decodeMs << " ms\n";
    EXPECT_LT(closeMs, 150) << "closing waited " << closeMs << " ms; a whole decode takes " << decodeMs
                            << " ms";
    EXPECT_GT(decodeMs, 400) << "the image decodes too fast for this test to mean anything";
    EXPECT_EQ(cache->imageCount(), 0u) << "the cancelled decode is not kept";
}

} // namespace
} // namespace strata::ui
