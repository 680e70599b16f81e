#include "SculptLayerJson.h"

#include "Base64.h"
#include "HalfFloat.h"
#include "LargeBuffer.h"
#include "ParallelFor.h"
#include "ZlibData.h"

#include <QByteArray>
#include <QJsonArray>
#include <QtEndian>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <memory>
#include <mutex>

namespace strata {

namespace {

constexpr qsizetype kKeyBytes = 3 * 4;
constexpr qsizetype kBlockBytes = qsizetype(SculptLayer::kBlockSamples) * 2;
constexpr qsizetype kRecordBytes = kKeyBytes + kBlockBytes;
// The most a layer may inflate to (the "blocks" check below) fits the frame's 32-bit length, so comparing
// that length with the expected size is exact.
static_assert(double(kMaxProjectFileBytes) * 8 < double(qint64(1) << 32));

void putInt(char* at, qint32 v)
{
    qToLittleEndian(v, at);
}

std::optional<double> finiteNumber(const QJsonValue& v)
{
    if (!v.isDouble() || !std::isfinite(v.toDouble())) return std::nullopt;
    return v.toDouble();
}

} // namespace

QJsonObject EncodedSculptLayer::toJson() const
{
    QJsonObject o = header;
    o.insert(QLatin1String(kSculptDataKey), QString::fromLatin1(data()));
    return o;
}

EncodedSculptLayer encodeSculptLayer(const SculptLayer& layer)
{
    const qsizetype n = qsizetype(layer.blocks().size());
    QByteArray raw(n * kRecordBytes, Qt::Uninitialized);
    char* keys = raw.data();
    char* low = keys + n * kKeyBytes;
    char* high = low + n * kBlockBytes / 2;
    for (const auto& [key, block] : layer.blocks()) {
        for (int axis = 0; axis < 3; ++axis, keys += 4) putInt(keys, key[size_t(axis)]);
        for (float v : *block) {
            const uint16_t h = floatToHalf(v);
            *low++ = char(h & 0xff);
            *high++ = char(h >> 8);
        }
    }
    const SculptLattice& l = layer.lattice();
    EncodedSculptLayer e;
    e.header[QStringLiteral("format")] = kSculptFormatVersion;
    e.header[QStringLiteral("origin")] = QJsonArray{double(l.origin.x), double(l.origin.y), double(l.origin.z)};
    e.header[QStringLiteral("spacing")] = double(l.spacing);
    e.header[QStringLiteral("blocks")] = qint64(n);
    e.bytes = zlibCompress(raw, 6).toBase64();
    e.size = e.bytes.size();
    return e;
}

QJsonObject sculptLayerToJson(const SculptLayer& layer)
{
    return encodeSculptLayer(layer).toJson();
}

EncodedSculptLayer encodedSculptLayerOf(const QJsonObject& value)
{
    EncodedSculptLayer e;
    e.header = value;
    e.header.remove(QLatin1String(kSculptDataKey));
    const QJsonValue data = value.value(QLatin1String(kSculptDataKey));
    // Latin-1: a character past it becomes '?', which base64 refuses as it refuses any past ASCII.
    if (data.isString()) e.bytes = data.toString().toLatin1();
    e.size = e.bytes.size();
    return e;
}

namespace {

struct Remembered {
    std::weak_ptr<const SculptLayer> layer;
    EncodedSculptLayer encoded;
};
constexpr size_t kRemembered = 4; // the document's layer, an undo step's, an autosave's, an export's

std::mutex& rememberedMutex()
{
    static std::mutex m;
    return m;
}
std::vector<Remembered>& remembered()
{
    static std::vector<Remembered> r;
    return r;
}

std::optional<EncodedSculptLayer> recall(const std::shared_ptr<const SculptLayer>& layer)
{
    std::lock_guard lock(rememberedMutex());
    for (const Remembered& r : remembered())
        if (r.layer.lock() == layer) return r.encoded; // a live layer: a dead one locks to null, never equal
    return std::nullopt;
}

} // namespace

void rememberSculptLayer(const std::shared_ptr<const SculptLayer>& layer, EncodedSculptLayer encoded)
{
    if (!layer) return;
    std::lock_guard lock(rememberedMutex());
    auto& r = remembered();
    std::erase_if(r, [&](const Remembered& e) { return e.layer.expired() || e.layer.lock() == layer; });
    if (r.size() >= kRemembered) r.erase(r.begin());
    r.push_back({layer, std::move(encoded)});
}

EncodedSculptLayer encodedSculptLayer(const std::shared_ptr<const SculptLayer>& layer)
{
    if (!layer) return {};
    if (auto encoded = recall(layer)) return *encoded;
    EncodedSculptLayer encoded = encodeSculptLayer(*layer);
    rememberSculptLayer(layer, encoded);
    return encoded;
}

QJsonObject sculptLayerToJson(const std::shared_ptr<const SculptLayer>& layer)
{
    if (!layer) return {};
    return encodedSculptLayer(layer).toJson();
}

std::optional<SculptLayer> sculptLayerFromJson(const QJsonValue& value, const QString& path,
                                               std::vector<Diagnostic>& errors)
{
    if (!value.isObject()) {
        errors.push_back({path, QStringLiteral("expected an object (the sculpt layer)")});
        return std::nullopt;
    }
    return sculptLayerFromEncoded(encodedSculptLayerOf(value.toObject()), path, errors);
}

std::optional<SculptLayer> sculptLayerFromEncoded(const EncodedSculptLayer& encoded, const QString& path,
                                                  std::vector<Diagnostic>& errors, std::optional<uint64_t>* blockHashSum)
{
    const size_t errorsBefore = errors.size();
    auto fail = [&](const QString& key, const QString& message) {
        errors.push_back({key.isEmpty() ? path : path + QLatin1Char('.') + key, message});
    };
    const QJsonObject& o = encoded.header;
    const QJsonValue format = o.value(QStringLiteral("format"));
    if (!format.isDouble() || format.toDouble() != kSculptFormatVersion) {
        fail(QStringLiteral("format"),
             QStringLiteral("expected %1 (the sculpt layer format this version reads)").arg(kSculptFormatVersion));
        return std::nullopt;
    }
    SculptLattice lattice;
    const QJsonArray origin = o.value(QStringLiteral("origin")).toArray();
    if (origin.size() != 3) fail(QStringLiteral("origin"), QStringLiteral("expected three numbers"));
    for (int axis = 0; axis < 3 && origin.size() == 3; ++axis) {
        const auto v = finiteNumber(origin[axis]);
        if (!v || std::abs(*v) > 1e6)
            fail(QStringLiteral("origin[%1]").arg(axis), QStringLiteral("expected a finite number within 1e6"));
        else
            lattice.origin[axis] = float(*v);
    }
    const auto spacing = finiteNumber(o.value(QStringLiteral("spacing")));
    if (!spacing || !(*spacing > 1e-6) || *spacing > 1e3)
        fail(QStringLiteral("spacing"), QStringLiteral("expected a number in (1e-6, 1000]"));
    else
        lattice.spacing = float(*spacing);
    const QJsonValue countValue = o.value(QStringLiteral("blocks"));
    const double count = countValue.toDouble(-1.0);
    if (!countValue.isDouble() || count < 0 || count != std::floor(count) ||
        count * double(kRecordBytes) > double(kMaxProjectFileBytes) * 8)
        fail(QStringLiteral("blocks"), QStringLiteral("expected a whole number of blocks"));
    if (errors.size() != errorsBefore) return std::nullopt;

    const QString dataKey = QLatin1String(kSculptDataKey);
    const qsizetype expected = qsizetype(count) * kRecordBytes;
    // The data's bytes, inflated, and the blocks pass through fresh memory of megabytes: large buffers,
    // one page fault a huge page (core/LargeBuffer.h), not ~120 ms of faults for a 1,000-stroke layer.
    const std::optional<qsizetype> compressedSize = base64DecodedSize(encoded.data());
    LargeBuffer compressed{size_t(compressedSize.value_or(0))};
    const QByteArrayView framed = compressedSize && decodeBase64(encoded.data(), compressed.data())
                                      ? QByteArrayView(compressed.data(), *compressedSize)
                                      : QByteArrayView();
    // qCompress's first four bytes are the length it inflates to (big-endian): checked before inflating,
    // so that a damaged length cannot ask for gigabytes.
    // zlib inflates at most ~1032:1, so a length past that is a lie that would only cost memory.
    if (zlibFramedLength(framed) != quint32(expected) || expected > framed.size() * 1032) {
        fail(dataKey, QStringLiteral("damaged: not the base64 zlib data of %1 blocks").arg(qint64(count)));
        return std::nullopt;
    }
    LargeBuffer raw{size_t(expected)};
    if (!zlibUncompress(framed, raw.data())) {
        fail(dataKey, QStringLiteral("damaged: the zlib data does not inflate to %1 blocks").arg(qint64(count)));
        return std::nullopt;
    }

    const qsizetype n = qsizetype(count);
    const char* keys = raw.data();
    const auto* low = reinterpret_cast<const unsigned char*>(keys + n * kKeyBytes);
    const auto* high = low + n * kBlockBytes / 2;
    const auto where = [&](qsizetype b) { return QStringLiteral("block %1 of %2").arg(b).arg(n); };
    std::vector<SculptLayer::BlockKey> blockKeys(static_cast<size_t>(n));
    // The first block whose key is damaged, and what is wrong with it; blocks before it are decoded, so
    // that a damaged offset before it is named instead (the first damage in the file).
    qsizetype keyed = n;
    QString keyProblem;
    for (qsizetype b = 0; b < n; ++b) {
        const char* k = keys + b * kKeyBytes;
        const SculptLayer::BlockKey key{qFromLittleEndian<qint32>(k), qFromLittleEndian<qint32>(k + 4),
                                        qFromLittleEndian<qint32>(k + 8)};
        const auto outside = [](int index) { return index < -kSculptMaxBlockIndex || index > kSculptMaxBlockIndex; };
        if (outside(key[0]) || outside(key[1]) || outside(key[2]))
            keyProblem = QStringLiteral("damaged: %1 lies outside any grid").arg(where(b));
        else if (b > 0 && !(blockKeys[size_t(b - 1)] < key))
            keyProblem = QStringLiteral("damaged: %1 is out of order or repeated").arg(where(b));
        if (!keyProblem.isEmpty()) {
            keyed = b;
            break;
        }
        blockKeys[size_t(b)] = key;
    }
    // The offsets on every core (a layer of 13,000 blocks: ~13 ms on one), a chunk of blocks an item; the
    // first damaged block is the one named, whichever thread finds it.
    constexpr qsizetype kChunk = 256;
    // The blocks in one large buffer that each block shares (the aliasing shared_ptr): it lives while any
    // of them does, so a layer read stays at most this size however few of its blocks strokes leave.
    using Block = SculptLayer::Block;
    const auto arena = std::make_shared<LargeBuffer>(size_t(keyed) * sizeof(Block));
    Block* const first = reinterpret_cast<Block*>(arena->data());
    std::uninitialized_default_construct_n(first, keyed); // trivial: the blocks' lifetimes begin
    std::atomic<qsizetype> firstDamaged{keyed};
    // Each chunk's sum of block hashes (wrapping, so the order of the sums does not matter), and whether
    // a block of zeros was among them.
    std::vector<uint64_t> hashSums(size_t((keyed + kChunk - 1) / kChunk), 0);
    std::atomic<bool> zeroBlock{false};
    parallelFor(hashSums.size(), 0, [&](size_t chunk) {
        const qsizetype end = std::min(keyed, qsizetype(chunk + 1) * kChunk);
        for (qsizetype b = qsizetype(chunk) * kChunk; b < end; ++b) {
            Block& block = first[b];
            for (int i = 0; i < SculptLayer::kBlockSamples; ++i) {
                const size_t at = size_t(b) * SculptLayer::kBlockSamples + size_t(i);
                const float v = halfToFloat(uint16_t(low[at] | high[at] << 8)) + 0.0f; // -0 is 0 (as set() stores it)
                if (!std::isfinite(v) || std::abs(v) > kSculptMaxOffset) {
                    for (qsizetype seen = firstDamaged.load(); b < seen && !firstDamaged.compare_exchange_weak(seen, b);) {
                    }
                    return;
                }
                block[size_t(i)] = v;
            }
            const uint64_t h = SculptLayer::blockHash(blockKeys[size_t(b)], block);
            if (h == 0) zeroBlock = true;
            hashSums[chunk] += h;
        }
    });
    if (const qsizetype b = firstDamaged.load(); b < keyed) {
        fail(dataKey, QStringLiteral("damaged: %1 holds an offset that is not a finite number within %2")
                          .arg(where(b))
                          .arg(double(kSculptMaxOffset)));
        return std::nullopt;
    }
    if (keyed < n) {
        fail(dataKey, keyProblem);
        return std::nullopt;
    }
    // A file with blocks of zeros (Strata's never has: strokes prune them) would keep the whole buffer for
    // the blocks left after pruning: those are copied out instead, and the buffer goes with this function.
    SculptLayer::Blocks blocks;
    for (qsizetype b = 0; b < n; ++b) {
        const Block* block = first + b;
        if (!zeroBlock) blocks.emplace_hint(blocks.end(), blockKeys[size_t(b)], std::shared_ptr<const Block>(arena, block));
        else if (SculptLayer::blockHash(blockKeys[size_t(b)], *block) != 0)
            blocks.emplace_hint(blocks.end(), blockKeys[size_t(b)], std::make_shared<const Block>(*block));
    }
    SculptLayer layer(lattice);
    layer.assignBlocks(std::move(blocks));
    if (blockHashSum) {
        uint64_t sum = 0;
        for (uint64_t h : hashSums) sum += h; // a block of zeros hashes to 0: the sum is the pruned layer's
        *blockHashSum = sum;
    }
    return layer;
}

} // namespace strata
