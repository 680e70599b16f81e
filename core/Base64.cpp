#include "Base64.h"

#include <array>
#include <cstdint>

namespace strata {
namespace {

constexpr uint8_t kInvalid = 0xff;

constexpr std::array<uint8_t, 128> makeTable()
{
    std::array<uint8_t, 128> t{};
    for (auto& v : t) v = kInvalid;
    const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    for (uint8_t i = 0; i < 64; ++i) t[size_t(alphabet[i])] = i;
    return t;
}
constexpr std::array<uint8_t, 128> kTable = makeTable();

// The six bits of one character; kInvalid outside the alphabet.
inline uint32_t sextet(unsigned char c)
{
    return c < 128 ? kTable[c] : kInvalid;
}

} // namespace

std::optional<qsizetype> base64DecodedSize(QByteArrayView text)
{
    const qsizetype n = text.size();
    if (n % 4 != 0) return std::nullopt;
    if (n == 0) return 0;
    const int padding = text[n - 1] == '=' ? (text[n - 2] == '=' ? 2 : 1) : 0;
    return n / 4 * 3 - padding;
}

bool decodeBase64(QByteArrayView text, char* out)
{
    const qsizetype n = text.size();
    if (n % 4 != 0) return false;
    if (n == 0) return true;
    const auto* in = reinterpret_cast<const unsigned char*>(text.data());
    const int padding = in[n - 1] == '=' ? (in[n - 2] == '=' ? 2 : 1) : 0;
    auto* to = reinterpret_cast<unsigned char*>(out);
    const qsizetype whole = padding ? n - 4 : n; // the quads without padding
    uint32_t bad = 0;
    for (qsizetype i = 0; i < whole; i += 4) {
        const uint32_t a = sextet(in[i]), b = sextet(in[i + 1]), c = sextet(in[i + 2]), d = sextet(in[i + 3]);
        bad |= (a | b | c | d) & 0x80u; // one test after the loop, not four branches a quad
        const uint32_t v = a << 18 | b << 12 | c << 6 | d;
        *to++ = uint8_t(v >> 16);
        *to++ = uint8_t(v >> 8);
        *to++ = uint8_t(v);
    }
    if (bad) return false;
    if (padding) {
        const qsizetype i = n - 4;
        const uint32_t a = sextet(in[i]), b = sextet(in[i + 1]);
        const uint32_t c = padding == 2 ? 0 : sextet(in[i + 2]);
        if ((a | b | c) & 0x80u) return false;
        const uint32_t v = a << 18 | b << 12 | c << 6;
        *to++ = uint8_t(v >> 16);
        if (padding == 1) *to++ = uint8_t(v >> 8);
    }
    return true;
}

std::optional<QByteArray> decodeBase64(QByteArrayView text)
{
    const std::optional<qsizetype> size = base64DecodedSize(text);
    if (!size) return std::nullopt;
    QByteArray out(*size, Qt::Uninitialized);
    if (!decodeBase64(text, out.data())) return std::nullopt;
    return out;
}

} // namespace strata
