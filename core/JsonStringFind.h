#pragma once
// A long string member of a JSON document found in the document's bytes, without parsing them. The sculpt
// layer's base64 is nearly all of a sculpted project file (10 of its 10.1 MiB for 1,000 strokes), and Qt's
// JSON copies it at every step: parsed (Latin-1), read (a 21 MB UTF-16 QString), written (back to UTF-8).
// Cutting it out lets Qt parse and write the small rest, and the layer decode from the file's own bytes.
//
// This is a finder, not a validator: Qt still parses everything around the string, and the string's
// characters are only checked by whoever reads them (base64 refuses anything else). It answers only when
// the way to the string is plain, so that what it finds is what Qt would read at that path; whenever it
// does not answer, the caller parses the whole document with Qt, which is never wrong, only slower.

#include <QByteArrayView>

#include <optional>
#include <span>
#include <string_view>

namespace strata {

// The characters between a string's quotes: json[begin, begin + size).
struct JsonStringSpan {
    qsizetype begin = 0;
    qsizetype size = 0;
};

// Where the string at `path` (member keys from the root object down) lies in `json`. Found only when every
// object on the way is well formed as far as it was scanned, each key on the path appears exactly once in
// its object, no key of those objects is written with escapes (one could spell a key on the path), and the
// string itself has no escapes. Scanning is iterative, so a hostile depth of brackets costs no stack.
std::optional<JsonStringSpan> findJsonString(QByteArrayView json, std::span<const std::string_view> path);

} // namespace strata
