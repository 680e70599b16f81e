#pragma once
// Strict base64 (RFC 4648, the standard alphabet, padded), decoded from the project file's own bytes: the
// sculpt layer's data is millions of characters, and QByteArray::fromBase64 takes ~6 ns a character on the
// 2-core VM where this table loop takes under 1 (docs/benchmarks.md, "Sculpting").

#include <QByteArray>
#include <QByteArrayView>

#include <optional>

namespace strata {

// The bytes `text` encodes; nullopt when it is not base64 as QByteArray::toBase64 writes it: a length that
// is not a multiple of four, a byte outside the alphabet (any byte past ASCII, so any UTF-8 or Latin-1
// character past it), padding anywhere but the last two places.
std::optional<QByteArray> decodeBase64(QByteArrayView text);
// The same into memory of the caller's (a large buffer: core/LargeBuffer.h): `out` has room for
// base64DecodedSize(text) bytes, nullopt when text's length cannot be base64's. False when it is not base64.
std::optional<qsizetype> base64DecodedSize(QByteArrayView text);
bool decodeBase64(QByteArrayView text, char* out);

} // namespace strata
