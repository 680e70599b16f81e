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

QJsonObject sculptLayerToJson(const SculptLayer& layer);
// The same, encoded once per layer: a layer that was read is written back as its file held it, and one
// written is not compressed again (~0.4 s for the 13 MB of a 1,000-stroke layer on the 2-core VM) by the
// next save, autosave or export that carries it. Layers are immutable once shared (Project::sculpt), so the
// layer's identity is its content; the last few layers are remembered, and only while they live.
QJsonObject sculptLayerToJson(const std::shared_ptr<const SculptLayer>& layer);
// What `json` holds is `layer` (the reader read it from there).
void rememberSculptLayerJson(const std::shared_ptr<const SculptLayer>& layer, const QJsonObject& json);

// Reads "sculpt" (at JSON path `path`); problems go to `errors`, each naming the path and what was wrong,
// and the result is empty then.
std::optional<SculptLayer> sculptLayerFromJson(const QJsonValue& value, const QString& path,
                                               std::vector<Diagnostic>& errors);

} // namespace strata
