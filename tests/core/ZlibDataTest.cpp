// The sculpt layer's zlib data (core/ZlibData.h): frames written with libdeflate read with Qt's zlib and
// the other way round (files from before libdeflate, and older readers of new files), and a damaged frame
// is refused, never read as other bytes.

#include "ZlibData.h"

#include <gtest/gtest.h>

#include <QByteArray>

#include <random>

using namespace strata;

namespace {

// Half-predictable bytes, as the layer's planes are: long runs, then noise.
QByteArray sample(qsizetype length, unsigned seed)
{
    std::mt19937 random(seed);
    QByteArray bytes(length, Qt::Uninitialized);
    for (qsizetype i = 0; i < length; ++i) bytes[i] = char((i / 97) % 3 == 0 ? random() : i / 1000);
    return bytes;
}

} // namespace

TEST(ZlibData, FramesReadBothWaysWithQtsZlib)
{
    for (const qsizetype length : {qsizetype(0), qsizetype(1), qsizetype(1000), qsizetype(3'000'000)}) {
        SCOPED_TRACE(length);
        const QByteArray raw = sample(length, unsigned(length));
        const QByteArray ours = zlibCompress(raw, 6);
        EXPECT_EQ(zlibFramedLength(ours), quint32(length));
        EXPECT_EQ(qUncompress(ours), raw) << "Qt cannot read what libdeflate wrote";
        const auto back = zlibUncompress(qCompress(raw, 9));
        ASSERT_TRUE(back.has_value()) << "libdeflate cannot read what Qt wrote";
        EXPECT_EQ(*back, raw);
        EXPECT_EQ(zlibUncompress(ours).value_or(QByteArray("x")), raw);
    }
}

TEST(ZlibData, RefusesDamagedFrames)
{
    const QByteArray raw = sample(100'000, 7);
    const QByteArray good = zlibCompress(raw, 6);
    ASSERT_TRUE(zlibUncompress(good).has_value());
    EXPECT_FALSE(zlibUncompress(good.left(3)).has_value()) << "no length";
    EXPECT_FALSE(zlibUncompress(good.left(good.size() - 1)).has_value()) << "cut short";
    EXPECT_FALSE(zlibUncompress(good + QByteArray(1, '\0')).has_value()) << "trailing bytes";
    QByteArray longer = good;
    longer[3] = char(longer[3] + 1); // says one byte more than the stream holds
    EXPECT_FALSE(zlibUncompress(longer).has_value()) << "a length the stream does not fill";
    QByteArray shorter = good;
    shorter[3] = char(shorter[3] - 1);
    EXPECT_FALSE(zlibUncompress(shorter).has_value()) << "a length the stream overruns";
    // A flipped byte in the middle: the stream breaks or its checksum does not match.
    for (qsizetype at : {good.size() / 3, good.size() / 2, good.size() - 2}) {
        QByteArray flipped = good;
        flipped[at] = char(flipped[at] ^ 0x10);
        EXPECT_FALSE(zlibUncompress(flipped).has_value()) << "a byte flipped at " << at;
    }
}
