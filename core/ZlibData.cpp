#include "ZlibData.h"

#include "LargeBuffer.h"

#include <QtEndian>

#include <libdeflate.h>

#include <memory>

namespace strata {

namespace {

constexpr qsizetype kLengthBytes = 4;

struct FreeCompressor {
    void operator()(libdeflate_compressor* c) const { libdeflate_free_compressor(c); }
};
struct FreeDecompressor {
    void operator()(libdeflate_decompressor* d) const { libdeflate_free_decompressor(d); }
};

} // namespace

QByteArray zlibCompress(QByteArrayView raw, int level)
{
    const std::unique_ptr<libdeflate_compressor, FreeCompressor> compressor(libdeflate_alloc_compressor(level));
    if (!compressor) return {};
    const size_t bound = libdeflate_zlib_compress_bound(compressor.get(), size_t(raw.size()));
    QByteArray framed(kLengthBytes + qsizetype(bound), Qt::Uninitialized);
    qToBigEndian(quint32(raw.size()), framed.data());
    const size_t written = libdeflate_zlib_compress(compressor.get(), raw.data(), size_t(raw.size()),
                                                    framed.data() + kLengthBytes, bound);
    if (written == 0) return {}; // cannot happen within the bound
    framed.truncate(kLengthBytes + qsizetype(written));
    return framed;
}

std::optional<quint32> zlibFramedLength(QByteArrayView framed)
{
    if (framed.size() < kLengthBytes) return std::nullopt;
    return qFromBigEndian<quint32>(framed.data());
}

bool zlibUncompress(QByteArrayView framed, char* out)
{
    const std::optional<quint32> length = zlibFramedLength(framed);
    if (!length) return false;
    if (*length == 0 && framed.size() == kLengthBytes) return true; // qCompress writes no stream for nothing
    const std::unique_ptr<libdeflate_decompressor, FreeDecompressor> decompressor(libdeflate_alloc_decompressor());
    if (!decompressor) return false;
    size_t read = 0, inflated = 0;
    const libdeflate_result r =
        libdeflate_zlib_decompress_ex(decompressor.get(), framed.data() + kLengthBytes,
                                      size_t(framed.size() - kLengthBytes), out, size_t(*length), &read, &inflated);
    return r == LIBDEFLATE_SUCCESS && inflated == size_t(*length) && read == size_t(framed.size() - kLengthBytes);
}

std::optional<QByteArray> zlibUncompress(QByteArrayView framed)
{
    const std::optional<quint32> length = zlibFramedLength(framed);
    if (!length) return std::nullopt;
    QByteArray raw(qsizetype(*length), Qt::Uninitialized);
    if (!zlibUncompress(framed, raw.data())) return std::nullopt;
    return raw;
}

std::optional<QByteArray> zlibInflateAtMost(QByteArrayView stream, qsizetype maxBytes, bool& tooLarge)
{
    tooLarge = false;
    const std::unique_ptr<libdeflate_decompressor, FreeDecompressor> decompressor(libdeflate_alloc_decompressor());
    if (!decompressor || maxBytes < 0) return std::nullopt;
    // Room for the most it may be: pages never written cost nothing (core/LargeBuffer.h).
    LargeBuffer out{size_t(maxBytes)};
    size_t read = 0, inflated = 0;
    const libdeflate_result r = libdeflate_zlib_decompress_ex(decompressor.get(), stream.data(), size_t(stream.size()),
                                                              out.data(), out.size(), &read, &inflated);
    if (r == LIBDEFLATE_INSUFFICIENT_SPACE) tooLarge = true;
    if (r != LIBDEFLATE_SUCCESS || read != size_t(stream.size())) return std::nullopt;
    return QByteArray(out.data(), qsizetype(inflated));
}

quint32 crc32Of(QByteArrayView data, quint32 crc)
{
    return libdeflate_crc32(crc, data.data(), size_t(data.size()));
}

} // namespace strata
