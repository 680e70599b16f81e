// Finding a long string in a JSON document's bytes (core/JsonStringFind.h): what it finds is what Qt reads
// at that path, it answers nothing when the way there is not plain, and no input makes it read past the
// bytes or recurse (the project reader runs it on every file it opens).

#include "JsonStringFind.h"

#include <gtest/gtest.h>

#include <QJsonDocument>
#include <QJsonObject>

#include <chrono>
#include <cstring>
#include <future>
#include <memory>
#include <string>
#include <string_view>

using namespace strata;

namespace {

constexpr std::string_view kPath[] = {"sculpt", "data"};

std::optional<std::string> found(const QByteArray& json)
{
    const auto span = findJsonString(json, kPath);
    if (!span) return std::nullopt;
    EXPECT_GE(span->begin, 1);
    EXPECT_LE(span->begin + span->size, json.size() - 1) << "inside the bytes, before a closing quote";
    return json.mid(span->begin, span->size).toStdString();
}

// What Qt reads at sculpt.data, when it reads a string there.
std::optional<std::string> qtReads(const QByteArray& json)
{
    const QJsonValue v = QJsonDocument::fromJson(json).object().value("sculpt").toObject().value("data");
    if (!v.isString()) return std::nullopt;
    return v.toString().toStdString();
}

} // namespace

TEST(JsonStringFind, FindsWhatQtReadsAtThePath)
{
    const char* documents[] = {
        R"({"sculpt": {"data": "QUJD"}})",
        " \n{ \"format\" : \"strata-project\" ,\t\"sculpt\" :{\"blocks\":3, \"data\" :\"QUJD\" , \"z\": [1, {\"data\": 2}]} }\n",
        // Brackets, quotes and the keys themselves inside other strings, arrays and objects are skipped.
        R"({"a": "}{][\"sculpt\":", "b": [{"sculpt": {"data": "no"}}, "]"], "sculpt": {"x": {"data": "no"}, "data": "yes"}, "c": -1.5e3})",
        R"({"sculpt": {"data": ""}, "t": true, "f": false, "n": null})",
    };
    for (const char* d : documents) {
        const QByteArray json(d);
        ASSERT_TRUE(qtReads(json).has_value()) << d;
        EXPECT_EQ(found(json), qtReads(json)) << d;
    }
    // Qt's own writing, indented and compact, of a document with the usual neighbours.
    QJsonObject sculpt{{"format", 1}, {"blocks", 2}, {"data", "AAAA+/90"}};
    const QJsonObject root{{"version", 1}, {"density", QJsonObject{{"preset", "cascades"}}}, {"sculpt", sculpt}};
    for (auto format : {QJsonDocument::Indented, QJsonDocument::Compact}) {
        const QByteArray json = QJsonDocument(root).toJson(format);
        EXPECT_EQ(found(json), std::optional<std::string>("AAAA+/90"));
    }
}

TEST(JsonStringFind, AnswersNothingWhereTheWayIsNotPlain)
{
    const char* documents[] = {
        R"({"sculpt": {"data": "QUJD"}, "sculpt": {"data": "RUZH"}})", // which one Qt keeps is Qt's to say
        R"({"sculpt": {"data": "QUJD", "data": "RUZH"}})",
        R"({"sc\u0075lpt": {"data": "QUJD"}})",                   // an escaped key could spell the path
        R"({"sculpt": {"d\u0061ta": "QUJD"}})",
        R"({"sculpt": {"data": "QU\nJD"}})",                      // an escape in the string
        R"({"sculpt": {"data": 12}})",
        R"({"sculpt": {"data": ["QUJD"]}})",
        R"({"sculpt": "QUJD"})",
        R"({"sculpt": {}})",
        R"({"other": {"data": "QUJD"}})",
        R"({"a": {"sculpt": {"data": "QUJD"}}})", // not at the root
        R"(["sculpt", {"data": "QUJD"}])",
        R"({"sculpt": {"data": "QUJD"}} trailing)", // found; Qt refuses what follows (the reader then parses whole)
        "",
        "{",
    };
    for (const char* d : documents) {
        const QByteArray json(d);
        if (std::string_view(d).ends_with("trailing")) {
            EXPECT_TRUE(found(json).has_value()) << "a finder, not a validator";
            continue;
        }
        EXPECT_FALSE(found(json).has_value()) << d;
    }
}

TEST(JsonStringFind, NoPrefixOfADocumentIsFoundAndNoneIsReadPast)
{
    // Copied into buffers of exactly their length, so that the sanitizers see a read past the end.
    const std::string whole = R"({"a": [1, "x\"y", {"b": null}], "sculpt": {"blocks": 4, "data": "QUJDRA=="}, "z": "}"})";
    ASSERT_TRUE(found(QByteArray::fromStdString(whole)).has_value());
    for (size_t n = 0; n < whole.size(); ++n) {
        const std::unique_ptr<char[]> bytes(new char[n + 1]);
        std::memcpy(bytes.get(), whole.data(), n);
        EXPECT_FALSE(findJsonString(QByteArrayView(bytes.get(), qsizetype(n)), kPath).has_value())
            << "the root object never closes in the first " << n << " bytes";
    }
}

TEST(JsonStringFind, ADocumentWithAByteOrderMarkIsReadPastIt)
{
    const QByteArray json = "\xef\xbb\xbf{\"sculpt\": {\"data\": \"QUJD\"}}";
    ASSERT_EQ(qtReads(json), std::optional<std::string>("QUJD")) << "Qt skips the mark";
    EXPECT_EQ(found(json), qtReads(json));
}

// Escapes before the long string (a kept unknown key of text, say) must not make the scan quadratic: it
// was, searching for the closing quote again after each escape (8 MiB of them: over a minute). Linear, it
// takes milliseconds; a scan still running after 30 s is the hang this guards against.
TEST(JsonStringFind, EscapesCostTheirLengthOnce)
{
    QByteArray notes;
    for (int i = 0; i < (4 << 20); ++i) notes += "\\n";
    const QByteArray json = "{\"notes\": \"" + notes + "\", \"sculpt\": {\"data\": \"QUJD\"}}";
    auto scan = std::async(std::launch::async, [&] { return found(json); });
    ASSERT_EQ(scan.wait_for(std::chrono::seconds(30)), std::future_status::ready) << "the scan hangs";
    EXPECT_EQ(scan.get(), std::optional<std::string>("QUJD"));
}

TEST(JsonStringFind, AHostileDepthOfBracketsCostsNoStack)
{
    constexpr int kDepth = 2'000'000;
    const QByteArray json = "{\"x\": " + QByteArray(kDepth, '[') + QByteArray(kDepth, ']') +
                            ", \"sculpt\": {\"data\": \"QUJD\"}}";
    EXPECT_EQ(found(json), std::optional<std::string>("QUJD"));
}
