#include "JsonStringFind.h"

#include <cstring>

namespace strata {
namespace {

// A cursor over the document that moves past whole tokens. Every step checks the end first: a truncated
// or hostile document makes it fail, never read past the bytes.
class Scanner {
public:
    explicit Scanner(QByteArrayView json) : data_(json.data()), size_(json.size()) {}

    qsizetype at() const { return at_; }
    void moveTo(qsizetype at) { at_ = at; }
    bool next(char c) const { return at_ < size_ && data_[at_] == c; }

    void skipSpace()
    {
        while (at_ < size_ && (data_[at_] == ' ' || data_[at_] == '\n' || data_[at_] == '\r' || data_[at_] == '\t'))
            ++at_;
    }
    // At a quote: past the closing one. The characters between them, and whether any is escaped; false
    // when the string never ends. One memchr for the quote and one for backslashes, each over the string
    // once, however many escapes it has (the long one is megabytes): a quote found is searched for again
    // only when an escape turns out to reach it.
    bool string(JsonStringSpan& span, bool& escaped)
    {
        const qsizetype begin = ++at_;
        escaped = false;
        const char* quote = nullptr;
        while (at_ < size_) {
            if (!quote || quote < data_ + at_)
                quote = static_cast<const char*>(std::memchr(data_ + at_, '"', size_t(size_ - at_)));
            if (!quote) return false;
            const auto* backslash = static_cast<const char*>(std::memchr(data_ + at_, '\\', size_t(quote - (data_ + at_))));
            if (!backslash) {
                span = {begin, quote - data_ - begin};
                at_ = quote - data_ + 1;
                return true;
            }
            escaped = true;
            at_ = backslash - data_ + 2; // the escaped character, a quote or not, does not end the string
        }
        return false;
    }
    // Past one value of any kind. Brackets are counted, not matched by kind: a document this misreads is
    // not JSON, and Qt refuses what is left of it (JsonStringFind.h).
    bool value()
    {
        skipSpace();
        if (at_ >= size_) return false;
        JsonStringSpan ignored;
        bool escaped = false;
        if (data_[at_] == '"') return string(ignored, escaped);
        if (data_[at_] == '{' || data_[at_] == '[') {
            qsizetype depth = 0;
            do {
                if (at_ >= size_) return false;
                const char c = data_[at_];
                if (c == '"') {
                    if (!string(ignored, escaped)) return false;
                    continue;
                }
                if (c == '{' || c == '[') ++depth;
                else if (c == '}' || c == ']') --depth;
                ++at_;
            } while (depth > 0);
            return true;
        }
        const qsizetype begin = at_; // a number, true, false or null: up to what ends it
        while (at_ < size_ && !endsScalar(data_[at_])) ++at_;
        return at_ > begin;
    }
    static bool endsScalar(char c)
    {
        return c == ',' || c == '}' || c == ']' || c == ' ' || c == '\n' || c == '\r' || c == '\t';
    }
    std::string_view text(JsonStringSpan s) const { return {data_ + s.begin, size_t(s.size)}; }

private:
    const char* data_;
    qsizetype size_;
    qsizetype at_ = 0;
};

// In the object at the cursor, the string at `path` below it; nullopt unless each key on the path is there
// exactly once and no key of the objects on the way is escaped. One pass: the cursor ends past the object,
// having descended into the member on the path where it met it (the long string is scanned once).
std::optional<JsonStringSpan> find(Scanner& s, std::span<const std::string_view> path)
{
    s.skipSpace();
    if (!s.next('{')) return std::nullopt;
    s.moveTo(s.at() + 1);
    std::optional<JsonStringSpan> found;
    bool seen = false;
    for (;;) {
        s.skipSpace();
        if (!s.next('"')) return std::nullopt; // an empty object, or not an object
        JsonStringSpan name;
        bool escaped = false;
        if (!s.string(name, escaped) || escaped) return std::nullopt;
        s.skipSpace();
        if (!s.next(':')) return std::nullopt;
        s.moveTo(s.at() + 1);
        s.skipSpace();
        if (s.text(name) == path.front()) {
            if (seen) return std::nullopt; // which of two Qt keeps is Qt's business: let it decide
            seen = true;
            if (path.size() > 1) {
                found = find(s, path.subspan(1));
            } else if (s.next('"')) {
                JsonStringSpan value;
                if (s.string(value, escaped) && !escaped) found = value;
            }
            if (!found) return std::nullopt;
        } else if (!s.value()) {
            return std::nullopt;
        }
        s.skipSpace();
        if (s.next(',')) {
            s.moveTo(s.at() + 1);
            continue;
        }
        if (!s.next('}')) return std::nullopt;
        s.moveTo(s.at() + 1);
        return found;
    }
}

} // namespace

std::optional<JsonStringSpan> findJsonString(QByteArrayView json, std::span<const std::string_view> path)
{
    if (path.empty()) return std::nullopt; // a document is an object here, never a string
    // A UTF-8 byte order mark, which Qt skips too; the span counts from the document's first byte.
    const qsizetype mark = json.startsWith("\xef\xbb\xbf") ? 3 : 0;
    Scanner s(json.sliced(mark));
    std::optional<JsonStringSpan> span = find(s, path);
    if (span) span->begin += mark;
    return span;
}

} // namespace strata
