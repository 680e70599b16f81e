#pragma once
// Dotted paths into nested JSON objects ("density.pillars[2].x"), for the project reader and writer.

#include <QJsonObject>
#include <QJsonValue>
#include <QString>
#include <QStringList>

#include <optional>

namespace strata::json {

// "a.b[2].c" -> {"a", "b", "[2]", "c"}: object keys and array indices in order; nullopt if malformed.
std::optional<QStringList> splitPath(const QString& path);

// The value at the path, or Undefined when any step is missing or of the wrong kind.
QJsonValue get(const QJsonObject& root, const QStringList& steps);
// Sets the value, creating objects on the way; fails (false) when a step crosses a non-object or an
// array index is past the end + 1.
bool set(QJsonObject& root, const QStringList& steps, const QJsonValue& value);
// Removes the key at the end of the path and then every object on the way that it left empty.
void remove(QJsonObject& root, const QStringList& steps);

// "\"abc\"", "true", "null", "an array", "an object", "3.5": how a message shows a value it did not want.
QString describe(const QJsonValue& v);

} // namespace strata::json
