#pragma once
// The sculpt layer in the project file (docs/project-format.md, "sculpt"): inside the JSON, so that the
// project and its layer are one file, written atomically together, carried by autosave, recovery and the
// project embedded in exported images with nothing else to keep in step.
//
//   "sculpt": { "format": 1, "origin": [x, y, z], "spacing": h, "blocks": N, "data": "<base64>" }
//
// `data` is zlib, framed as qCompress frames it (core/ZlibData.h), of: the N blocks' indices (three int32
// each, in increasing (bx, by, bz) order), then their 8 x 8 x 8 offsets (x fastest) as IEEE half floats
// in two planes, every low byte and then every high byte; little-endian. Halves because the layer holds halves (SculptLayer::set rounds to
// them): the file is exact, a layer read back equals the layer written bit for bit. Planes because the
// smooth offsets' high bytes repeat: zlib takes them to a fraction, where interleaved it could not
// (the layer of 1,000 strokes: 2.5x smaller than float32 records, docs/benchmarks.md).

#include "ProjectFile.h"
#include "SculptLayer.h"

#include <QByteArray>
#include <QByteArrayView>
#include <QJsonObject>
#include <QJsonValue>

#include <memory>
#include <optional>
#include <vector>

namespace strata {

inline constexpr const char* kSculptKey = "sculpt";
inline constexpr int kSculptFormatVersion = 1;
// Block indices beyond this lie kilometres outside any grid a project may have.
inline constexpr int kSculptMaxBlockIndex = 1 << 20;

// A layer as the file holds it: the members beside "data", and data's base64 text. The text is a span of
// the bytes it was read from when it was read (shared, not copied: that buffer lives as long as this does),
// or the encoder's own. Writers splice it into the document's bytes (projectToBytes), so that Qt's JSON
// never carries the megabytes (core/JsonStringFind.h).
struct EncodedSculptLayer {
    QJsonObject header; // format, origin, spacing, blocks, and any member this version does not know
    QByteArray bytes;   // holds the text
    qsizetype begin = 0;
    qsizetype size = 0;

    QByteArrayView data() const { return QByteArrayView(bytes).sliced(begin, size); }
    // The layer as one JSON object, data and all, for a document built whole (a test, the recovery file).
    QJsonObject toJson() const;
};

inline constexpr const char* kSculptDataKey = "data";

EncodedSculptLayer encodeSculptLayer(const SculptLayer& layer);
QJsonObject sculptLayerToJson(const SculptLayer& layer);
// The same, encoded once per layer: a layer that was read is written back as its file held it, and one
// written is not compressed again (~0.2 s for the 13 MB of a 1,000-stroke layer on the 2-core VM) by the
// next save, autosave or export that carries it. Layers are immutable once shared (Project::sculpt), so the
// layer's identity is its content; the last few layers are remembered, and only while they live.
EncodedSculptLayer encodedSculptLayer(const std::shared_ptr<const SculptLayer>& layer);
QJsonObject sculptLayerToJson(const std::shared_ptr<const SculptLayer>& layer);
// What `encoded` holds is `layer` (the reader read it from there).
void rememberSculptLayer(const std::shared_ptr<const SculptLayer>& layer, EncodedSculptLayer encoded);

// Reads "sculpt" (at JSON path `path`); problems go to `errors`, each naming the path and what was wrong,
// and the result is empty then.
std::optional<SculptLayer> sculptLayerFromJson(const QJsonValue& value, const QString& path,
                                               std::vector<Diagnostic>& errors);
// The same from the layer's members and its data apart (the data cut from the file's bytes). An object
// whose "data" is not a string has no text: it is damaged alike.
// The blocks of zeros a file may hold are dropped. `blockHashSum`, when given, gets the sum of
// SculptLayer::blockHash over the blocks, taken as they were decoded (SculptEdits::ofPruned takes it).
std::optional<SculptLayer> sculptLayerFromEncoded(const EncodedSculptLayer& encoded, const QString& path,
                                                  std::vector<Diagnostic>& errors,
                                                  std::optional<uint64_t>* blockHashSum = nullptr);
// `value` as an encoded layer, data copied out of its string (empty when it has none).
EncodedSculptLayer encodedSculptLayerOf(const QJsonObject& value);

} // namespace strata
