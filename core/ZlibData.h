#pragma once
// zlib data framed as qCompress frames it (the inflated length, four bytes big-endian, then a zlib stream),
// made and read with libdeflate: the sculpt layer's data is megabytes, and on the 2-core VM libdeflate
// inflates it ~2.5x faster than zlib (qUncompress) and deflates it faster too (docs/benchmarks.md,
// "Sculpting"). The frames are the same format both ways: files written by either read with the other.

#include <QByteArray>
#include <QByteArrayView>

#include <optional>

namespace strata {

// `raw` deflated at `level` (1-12; 6 is zlib's default), framed as qCompress frames it.
QByteArray zlibCompress(QByteArrayView raw, int level);
// The length a frame says it inflates to; nullopt when it is too short to say.
std::optional<quint32> zlibFramedLength(QByteArrayView framed);
// The bytes a frame inflates to; nullopt when it is not a whole zlib stream of exactly the length it
// says (a damaged stream, a wrong checksum, trailing bytes).
std::optional<QByteArray> zlibUncompress(QByteArrayView framed);
// The same into memory of the caller's, which has room for exactly the zlibFramedLength it says.
bool zlibUncompress(QByteArrayView framed, char* out);

// A bare zlib stream (no qCompress frame: a PNG's zTXt or iTXt text) inflated, when it inflates to at most
// `maxBytes`; `tooLarge` says whether it would have been more (a damaged stream says nothing of the kind).
std::optional<QByteArray> zlibInflateAtMost(QByteArrayView stream, qsizetype maxBytes, bool& tooLarge);

// zlib's CRC-32 of `data`, continuing from `crc` (0 to start): the checksum of a PNG chunk too.
quint32 crc32Of(QByteArrayView data, quint32 crc = 0);

} // namespace strata
