#include "JsonPath.h"

#include <QJsonArray>
#include <QJsonDocument>

namespace strata::json {

std::optional<QStringList> splitPath(const QString& path)
{
    QStringList steps;
    for (const QString& part : path.split(QLatin1Char('.'))) {
        if (part.isEmpty()) return std::nullopt;
        const qsizetype bracket = part.indexOf(QLatin1Char('['));
        const QString key = bracket < 0 ? part : part.left(bracket);
        if (key.isEmpty()) return std::nullopt;
        steps << key;
        if (bracket < 0) continue;
        QString rest = part.mid(bracket);
        while (!rest.isEmpty()) {
            const qsizetype close = rest.indexOf(QLatin1Char(']'));
            if (!rest.startsWith(QLatin1Char('[')) || close < 2) return std::nullopt;
            bool ok = false;
            const int index = rest.mid(1, close - 1).toInt(&ok);
            if (!ok || index < 0) return std::nullopt;
            steps << QStringLiteral("[%1]").arg(index);
            rest = rest.mid(close + 1);
        }
    }
    return steps;
}

namespace {

bool isIndex(const QString& step)
{
    return step.startsWith(QLatin1Char('['));
}
int indexOf(const QString& step)
{
    return step.mid(1, step.size() - 2).toInt();
}

QJsonValue getIn(const QJsonValue& node, const QStringList& steps, qsizetype at)
{
    if (at == steps.size()) return node;
    const QString& step = steps[at];
    if (isIndex(step)) {
        if (!node.isArray()) return QJsonValue(QJsonValue::Undefined);
        const QJsonArray a = node.toArray();
        const int i = indexOf(step);
        if (i >= a.size()) return QJsonValue(QJsonValue::Undefined);
        return getIn(a.at(i), steps, at + 1);
    }
    if (!node.isObject()) return QJsonValue(QJsonValue::Undefined);
    const QJsonObject o = node.toObject();
    if (!o.contains(step)) return QJsonValue(QJsonValue::Undefined);
    return getIn(o.value(step), steps, at + 1);
}

bool setIn(QJsonValue& node, const QStringList& steps, qsizetype at, const QJsonValue& value)
{
    if (at == steps.size()) {
        node = value;
        return true;
    }
    const QString& step = steps[at];
    if (isIndex(step)) {
        if (!node.isArray()) return false;
        QJsonArray a = node.toArray();
        const int i = indexOf(step);
        if (i > a.size()) return false;
        QJsonValue child = i < a.size() ? a.at(i) : QJsonValue(QJsonObject());
        if (!setIn(child, steps, at + 1, value)) return false;
        if (i == a.size())
            a.append(child);
        else
            a[i] = child;
        node = a;
        return true;
    }
    if (node.isUndefined() || node.isNull()) node = QJsonObject();
    if (!node.isObject()) return false;
    QJsonObject o = node.toObject();
    QJsonValue child = o.value(step);
    if (!setIn(child, steps, at + 1, value)) return false;
    o.insert(step, child);
    node = o;
    return true;
}

void removeIn(QJsonObject& o, const QStringList& steps, qsizetype at)
{
    const QString& step = steps[at];
    if (at + 1 == steps.size()) {
        o.remove(step);
        return;
    }
    if (!o.value(step).isObject() || isIndex(steps[at + 1])) return;
    QJsonObject child = o.value(step).toObject();
    removeIn(child, steps, at + 1);
    if (child.isEmpty())
        o.remove(step);
    else
        o.insert(step, child);
}

} // namespace

QJsonValue get(const QJsonObject& root, const QStringList& steps)
{
    return getIn(root, steps, 0);
}

bool set(QJsonObject& root, const QStringList& steps, const QJsonValue& value)
{
    QJsonValue node = root;
    if (!setIn(node, steps, 0, value)) return false;
    root = node.toObject();
    return true;
}

void remove(QJsonObject& root, const QStringList& steps)
{
    if (!steps.isEmpty()) removeIn(root, steps, 0);
}

QString describe(const QJsonValue& v)
{
    switch (v.type()) {
    case QJsonValue::Null:
        return QStringLiteral("null");
    case QJsonValue::Bool:
        return v.toBool() ? QStringLiteral("true") : QStringLiteral("false");
    case QJsonValue::Double:
        return QString::number(v.toDouble(), 'g', 10);
    case QJsonValue::String: {
        QString s = v.toString();
        if (s.size() > 40) s = s.left(40) + QStringLiteral("...");
        return QLatin1Char('"') + s + QLatin1Char('"');
    }
    case QJsonValue::Array:
        return QStringLiteral("an array");
    case QJsonValue::Object:
        return QStringLiteral("an object");
    case QJsonValue::Undefined:
        return QStringLiteral("nothing");
    }
    return {};
}

} // namespace strata::json
