// The project a PNG carries, in a chunk of Strata's own (render/PngProjectChunk.h): it reads back whole,
// images from earlier versions (OpenImageIO's chunk, before the image data) read the same, damage is said,
// and OpenImageIO keeps no copy of the project (it kept every one for the life of the process).

#include "ImageFile.h"
#include "PngProjectChunk.h"
#include "RenderedImage.h"

#include <QFile>
#include <QTemporaryDir>

#include <OpenImageIO/imageio.h>
#include <OpenImageIO/ustring.h>
#include <gtest/gtest.h>

#include <random>

namespace strata::render {
namespace {

RenderedImage grey(int w, int h)
{
    RenderedImage image;
    image.width = w;
    image.height = h;
    image.display.assign(size_t(w) * size_t(h) * 4, 30000);
    image.sceneLinear.assign(size_t(w) * size_t(h) * 4, 0.2f);
    return image;
}

// Text like a project's: `bytes` of it, different for each seed.
QByteArray projectText(qsizetype bytes, unsigned seed)
{
    std::mt19937 random(seed);
    QByteArray text = "{\"format\": \"strata-project\", \"data\": \"";
    while (text.size() < bytes - 3) text += "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/"[random() % 64];
    return text + "\"}";
}

// The chunk types of a PNG file, in order.
QList<QByteArray> chunkTypes(const QByteArray& png)
{
    QList<QByteArray> types;
    for (qsizetype at = 8; at + 8 <= png.size();) {
        const quint32 length = quint32(uchar(png[at])) << 24 | quint32(uchar(png[at + 1])) << 16 |
                               quint32(uchar(png[at + 2])) << 8 | quint32(uchar(png[at + 3]));
        types << png.mid(at + 4, 4);
        at += 12 + qsizetype(length);
    }
    return types;
}

QByteArray fileBytes(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

} // namespace

TEST(PngProjectChunk, TheProjectReadsBackWholeAfterTheImageData)
{
    QTemporaryDir dir;
    const QString path = dir.filePath("shot.png");
    const QByteArray project = projectText(3 << 20, 1);
    ASSERT_TRUE(writeImage(path, grey(16, 8), {}, project).ok());
    const Result<QByteArray> back = readProjectFromImage(path);
    ASSERT_TRUE(back.ok()) << back.message();
    EXPECT_EQ(*back, project);
    const QList<QByteArray> types = chunkTypes(fileBytes(path));
    ASSERT_GE(types.size(), 3);
    EXPECT_EQ(types.back(), "IEND");
    EXPECT_EQ(types[types.size() - 2], "tEXt") << "after the image data, just before IEND";
    EXPECT_EQ(types.count("tEXt") - types.mid(0, types.indexOf("IDAT")).count("tEXt"), 1)
        << "one project chunk, none before the pixels";
    // The image itself still decodes (OpenImageIO reads it as before).
    auto in = OIIO::ImageInput::open(path.toStdString());
    ASSERT_TRUE(in);
    EXPECT_EQ(in->spec().width, 16);
    EXPECT_TRUE(in->spec().get_string_attribute("strata:project").empty()) << "not OpenImageIO's attribute any more";
}

TEST(PngProjectChunk, ImagesFromEarlierVersionsRead)
{
    // What Strata wrote before: OpenImageIO's tEXt chunk, before the image data.
    QTemporaryDir dir;
    const QString path = dir.filePath("old.png");
    const QByteArray project = projectText(5000, 2);
    OIIO::ImageSpec spec(4, 4, 4, OIIO::TypeDesc::UINT8);
    spec.attribute("strata:project", std::string(project.constData(), size_t(project.size())));
    auto out = OIIO::ImageOutput::create(path.toStdString());
    ASSERT_TRUE(out && out->open(path.toStdString(), spec));
    std::vector<unsigned char> pixels(4 * 4 * 4, 128);
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, pixels.data()));
    ASSERT_TRUE(out->close());
    const Result<QByteArray> back = readProjectFromImage(path);
    ASSERT_TRUE(back.ok()) << back.message();
    EXPECT_EQ(*back, project);
}

TEST(PngProjectChunk, OpenImageIOKeepsNoCopyOfTheProject)
{
    // OpenImageIO interns string attributes and never frees them: a studio that exported a 10 MB sculpted
    // project a hundred times held ~2 GB. Writing and reading the chunk ourselves keeps nothing.
    QTemporaryDir dir;
    const size_t before = OIIO::ustring::memory();
    for (unsigned n = 0; n < 3; ++n) {
        const QString path = dir.filePath(QStringLiteral("shot%1.png").arg(n));
        const QByteArray project = projectText(2 << 20, 10 + n);
        ASSERT_TRUE(writeImage(path, grey(8, 8), {}, project).ok());
        const Result<QByteArray> back = readProjectFromImage(path);
        ASSERT_TRUE(back.ok() && *back == project);
    }
    EXPECT_LT(OIIO::ustring::memory() - before, size_t(1) << 20) << "6 MB of projects written and read";
}

TEST(PngProjectChunk, DamageIsSaid)
{
    QTemporaryDir dir;
    const QString path = dir.filePath("shot.png");
    const QByteArray project = projectText(100000, 3);
    ASSERT_TRUE(writeImage(path, grey(8, 8), {}, project).ok());
    const QByteArray good = fileBytes(path);
    auto readOf = [&](const QByteArray& bytes) {
        const QString damaged = dir.filePath("damaged.png");
        QFile f(damaged);
        EXPECT_TRUE(f.open(QIODevice::WriteOnly | QIODevice::Truncate) && f.write(bytes) == bytes.size());
        f.close();
        return readProjectFromImage(damaged);
    };
    QByteArray flipped = good;
    flipped[good.indexOf("strata:project") + 5000] ^= 0x20;
    EXPECT_NE(readOf(flipped).message().find("fails its checksum"), std::string::npos) << readOf(flipped).message();
    const Result<QByteArray> cut = readOf(good.left(good.indexOf("strata:project") + 50000));
    EXPECT_NE(cut.message().find("truncated"), std::string::npos) << cut.message();
    const Result<QByteArray> noEnd = readOf(good.left(good.size() - 12));
    EXPECT_TRUE(noEnd.ok()) << "the chunk is whole; the missing IEND is the pixels' reader's business";
    EXPECT_NE(readOf("not a png at all").message().find("cannot read: not a PNG"), std::string::npos);
    // A file that does not end in IEND gets no chunk (and the export that wrote it fails, naming it).
    const QString odd = dir.filePath("odd.png");
    QFile f(odd);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly) && f.write(good.left(good.size() - 12)) > 0);
    f.close();
    const Status appended = appendProjectChunk(odd, "{}");
    ASSERT_FALSE(appended.ok());
    EXPECT_NE(appended.message().find("IEND"), std::string::npos) << appended.message();
}

} // namespace strata::render
