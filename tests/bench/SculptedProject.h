#pragma once
// The benchmarks' sculpted project (issue 15's "1,000 strokes" target): the default project as JSON,
// without or with 1,000 strokes of 4 dabs each on the rock's surface, built once and cached. Both the CPU
// benchmarks (SculptBench.cpp) and the export's (ExportImageBench.cpp) read the same bytes.

#include <QByteArray>

namespace strata::bench {

const QByteArray& defaultProjectBytes(bool withStrokes);

} // namespace strata::bench
