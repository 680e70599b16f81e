// Strict base64 decoding of the sculpt layer's data (core/Base64.h): what Qt writes reads back byte for
// byte, and anything else is refused (a damaged layer is an error, never a silently different layer).

#include "Base64.h"

#include <gtest/gtest.h>

#include <QByteArray>

#include <random>

using namespace strata;

TEST(Base64, ReadsWhatQtWritesForEveryPadding)
{
    std::mt19937 random(64);
    for (int length = 0; length < 200; ++length) {
        QByteArray bytes(length, Qt::Uninitialized);
        for (char& c : bytes) c = char(random());
        const QByteArray text = bytes.toBase64();
        const auto decoded = decodeBase64(text);
        ASSERT_TRUE(decoded.has_value()) << "length " << length;
        EXPECT_EQ(*decoded, bytes) << "length " << length;
    }
}

TEST(Base64, RefusesWhatIsNotPaddedBase64)
{
    EXPECT_FALSE(decodeBase64("QUJD RA==").has_value()) << "a space";
    EXPECT_FALSE(decodeBase64("QUJDRA=").has_value()) << "a length not a multiple of four";
    EXPECT_FALSE(decodeBase64("QUJDRA").has_value()) << "unpadded";
    EXPECT_FALSE(decodeBase64("QU=DRA==").has_value()) << "padding inside";
    EXPECT_FALSE(decodeBase64("QUJDR=A=").has_value()) << "padding before the last character";
    EXPECT_FALSE(decodeBase64("QUJ\xc3\xa9" "A==").has_value()) << "a character past ASCII (UTF-8)";
    EXPECT_FALSE(decodeBase64("QUJD\xe9" "A==").has_value()) << "a byte past ASCII (Latin-1)";
    EXPECT_FALSE(decodeBase64(QByteArrayView("QUJD\0A==", 8)).has_value()) << "a NUL";
    EXPECT_FALSE(decodeBase64("QUJ-RA==").has_value()) << "the URL alphabet";
    EXPECT_EQ(decodeBase64("QUJDRA==").value(), QByteArray("ABCD"));
    EXPECT_EQ(decodeBase64("").value(), QByteArray());
}
