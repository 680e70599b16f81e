// The project a PNG carries, in a chunk of Strata's own (render/PngProjectChunk.h): it reads back whole,
// images from earlier versions (OpenImageIO's chunk, before the image data) read the same, damage is said,
// and OpenImageIO keeps no copy of the project (it kept every one for the life of the process).

#include "ImageFile.h"
#include "PngProjectChunk.h"
#include "RenderedImage.h"
#include "ZlibData.h"

#include <QFile>
#include <QTemporaryDir>
#include <QtEndian>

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

bool writeBytes(const QString& path, const QByteArray& bytes)
{
    QFile f(path);
    return f.open(QIODevice::WriteOnly | QIODevice::Truncate) && f.write(bytes) == bytes.size();
}

// `png` with a chunk of `type` holding `data` inserted before its IEND, its length and CRC as PNG has them.
QByteArray withChunk(const QByteArray& png, const QByteArray& type, const QByteArray& data)
{
    QByteArray chunk(4, '\0');
    qToBigEndian(quint32(data.size()), chunk.data());
    chunk += type + data;
    QByteArray crc(4, '\0');
    qToBigEndian(crc32Of(data, crc32Of(type)), crc.data());
    QByteArray out = png;
    out.insert(png.size() - 12, chunk + crc);
    return out;
}

// A bare zlib stream of `text` (qCompress's frame without its four-byte length).
QByteArray zlibOf(const QByteArray& text)
{
    return qCompress(text).sliced(4);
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
        << "one text chunk after the pixels: the project's";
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
    spec.attribute("Software", "Strata");
    spec.attribute("oiio:ColorSpace", "sRGB");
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

TEST(PngProjectChunk, AnImageReSavedWithItsTextCompressedReads)
{
    // A tool that re-saves the image may write the project as zTXt or iTXt (ImageMagick compresses long
    // texts into zTXt): the project reads the same.
    QTemporaryDir dir;
    const QString bare = dir.filePath("bare.png");
    ASSERT_TRUE(writeImage(bare, grey(4, 4), {}, {}).ok());
    const QByteArray png = fileBytes(bare);
    const QByteArray project = projectText(200000, 4);
    const QByteArray key = QByteArray("strata:project") + '\0';
    const QList<std::pair<const char*, QByteArray>> cases = {
        {"zTXt", key + '\0' + zlibOf(project)},
        {"iTXt", key + QByteArray("\1\0", 2) + "en" + '\0' + "Strata project" + '\0' + zlibOf(project)},
        {"iTXt", key + QByteArray("\0\0", 2) + '\0' + '\0' + project},
    };
    for (const auto& [type, data] : cases) {
        const QString path = dir.filePath(QStringLiteral("resaved.png"));
        ASSERT_TRUE(writeBytes(path, withChunk(png, type, data)));
        const Result<QByteArray> back = readProjectFromImage(path);
        ASSERT_TRUE(back.ok()) << type << ": " << back.message();
        EXPECT_EQ(*back, project) << type;
    }
    // Compressed or not, a project past the limit is refused, and a stream that does not inflate is damage.
    const QString big = dir.filePath(QStringLiteral("big.png"));
    ASSERT_TRUE(writeBytes(big, withChunk(png, "zTXt", key + '\0' + zlibOf(QByteArray(3 << 20, ' ')))));
    const Result<std::optional<QByteArray>> over = readProjectChunk(big, 1 << 20);
    EXPECT_NE(over.message().find("more than the 1 MiB"), std::string::npos) << over.message();
    const QString broken = dir.filePath(QStringLiteral("broken.png"));
    ASSERT_TRUE(writeBytes(broken, withChunk(png, "zTXt", key + '\0' + zlibOf(project).left(1000))));
    EXPECT_NE(readProjectFromImage(broken).message().find("does not inflate"), std::string::npos);
}

TEST(PngProjectChunk, AChunkLongerThanTheFileIsTruncationNotAnAllocation)
{
    QTemporaryDir dir;
    const QString path = dir.filePath("shot.png");
    ASSERT_TRUE(writeImage(path, grey(4, 4), {}, projectText(1000, 5)).ok());
    QByteArray bytes = fileBytes(path);
    const qsizetype at = bytes.indexOf("strata:project") - 8; // the chunk's length
    qToBigEndian(quint32(60 << 20), bytes.data() + at);
    const QString damaged = dir.filePath("damaged.png");
    ASSERT_TRUE(writeBytes(damaged, bytes));
    const Result<QByteArray> read = readProjectFromImage(damaged);
    EXPECT_NE(read.message().find("truncated"), std::string::npos) << read.message();
    qToBigEndian(quint32(0x90000000u), bytes.data() + at);
    ASSERT_TRUE(writeBytes(damaged, bytes));
    EXPECT_NE(readProjectFromImage(damaged).message().find("length is not PNG's"), std::string::npos);
}

} // namespace strata::render
