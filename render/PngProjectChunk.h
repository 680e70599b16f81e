#pragma once
// The project a Strata PNG carries: one tEXt chunk, keyword "strata:project", the project's JSON as its
// text (its UTF-8 bytes, as OpenImageIO wrote it before, so that images from earlier versions read the
// same). Written and read here rather than through OpenImageIO, whose string attributes are interned for
// the life of the process: a sculpted project is megabytes, and every export and every image opened kept
// about twice its size for good (20 MB for a 1,000-stroke layer; tests/render/PngProjectChunkTest.cpp),
// besides the time (docs/benchmarks.md, "Sculpting").

#include "RenderStatus.h"

#include <QByteArray>
#include <QByteArrayView>
#include <QString>

#include <optional>

namespace strata::render {

// Appends the chunk to the PNG file at `path` (just written, not yet anywhere a reader looks), before its
// IEND: after the image data, which readers that only decode pixels stop short of. Fails, naming why, when
// the file does not end in an IEND chunk or the write does not complete (a full disk).
Status appendProjectChunk(const QString& path, QByteArrayView json);

// The text of the first chunk with that keyword in the PNG at `path`, wherever it is (earlier versions put it
// before the image data), read chunk by chunk without the image, and returned as soon as it is found;
// nullopt when the file has none before its IEND. A zTXt or iTXt chunk with the keyword is read too (tools
// that re-save an image may compress its texts). Fails when the file is not a PNG, ends before the chunk or
// its IEND, a chunk's length is not PNG's, or the project chunk's checksum is wrong or it does not inflate; a
// project larger than `maxBytes` fails too.
Result<std::optional<QByteArray>> readProjectChunk(const QString& path, qint64 maxBytes);

} // namespace strata::render
