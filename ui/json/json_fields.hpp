#pragma once
// Reading the fields of a JSON object for vgyro's files (sessions, remembered column
// mappings): every error names the file and the field's path ("s.json: field
// 'source.kind': expected ...") and is a JsonFieldError.

#include "ui/json/json_field_error.hpp"

#include <QJsonArray>
#include <QJsonObject>
#include <QString>
#include <QStringList>
#include <cmath>
#include <utility>
#include <vector>

namespace vgyro::ui {

// Fields of one JSON object; path is the object's own place ("source."), "" at the root.
class JsonFields {
public:
    JsonFields(QJsonObject object, QString fileName, QString path)
        : object_(std::move(object))
        , fileName_(std::move(fileName))
        , path_(std::move(path)) {}

    [[noreturn]] void fail(const QString& key, const QString& expected) const {
        throw JsonFieldError(QStringLiteral("%1: field '%2%3': expected %4")
                                 .arg(fileName_, path_, key, expected)
                                 .toStdString());
    }
    bool has(const QString& key) const { return object_.contains(key); }
    JsonFields object(const QString& key) const {
        if (!object_.value(key).isObject()) {
            fail(key, QStringLiteral("an object"));
        }
        return {object_.value(key).toObject(), fileName_, path_ + key + QLatin1Char('.')};
    }
    double number(const QString& key) const {
        const QJsonValue v = object_.value(key);
        if (!v.isDouble() || !std::isfinite(v.toDouble())) {
            fail(key, QStringLiteral("a finite number"));
        }
        return v.toDouble();
    }
    // A finite number in minimum..maximum.
    double numberIn(const QString& key, double minimum, double maximum) const {
        const double v = number(key);
        if (v < minimum || v > maximum) {
            fail(key, QStringLiteral("a number from %1 to %2").arg(minimum).arg(maximum));
        }
        return v;
    }
    // A whole number in minimum..maximum (a number beyond int would not convert).
    int wholeNumberIn(const QString& key, int minimum, int maximum) const {
        const double v = number(key);
        if (v < minimum || v > maximum || v != std::floor(v)) {
            fail(key, QStringLiteral("a whole number from %1 to %2").arg(minimum).arg(maximum));
        }
        return static_cast<int>(v);
    }
    // The value of the (name, value) pair of `choices` whose name the field holds.
    template <typename Value>
    Value choice(const QString& key, const std::vector<std::pair<QString, Value>>& choices) const {
        const QString name = text(key);
        QStringList names;
        for (const auto& [choiceName, value] : choices) {
            if (choiceName == name) {
                return value;
            }
            names << QLatin1Char('"') + choiceName + QLatin1Char('"');
        }
        fail(key, QStringLiteral("one of ") + names.join(QStringLiteral(", ")));
    }
    bool boolean(const QString& key) const {
        if (!object_.value(key).isBool()) {
            fail(key, QStringLiteral("true or false"));
        }
        return object_.value(key).toBool();
    }
    QString text(const QString& key) const {
        if (!object_.value(key).isString()) {
            fail(key, QStringLiteral("a string"));
        }
        return object_.value(key).toString();
    }
    std::vector<double> numberList(const QString& key) const {
        if (!object_.value(key).isArray()) {
            fail(key, QStringLiteral("an array of numbers"));
        }
        std::vector<double> values;
        for (const QJsonValue& v : object_.value(key).toArray()) {
            if (!v.isDouble()) {
                fail(key, QStringLiteral("an array of numbers"));
            }
            values.push_back(v.toDouble());
        }
        return values;
    }

    QStringList textList(const QString& key) const {
        if (!object_.value(key).isArray()) {
            fail(key, QStringLiteral("an array of strings"));
        }
        QStringList values;
        for (const QJsonValue& v : object_.value(key).toArray()) {
            if (!v.isString()) {
                fail(key, QStringLiteral("an array of strings"));
            }
            values << v.toString();
        }
        return values;
    }

private:
    QJsonObject object_;
    QString fileName_;
    QString path_;
};

} // namespace vgyro::ui
