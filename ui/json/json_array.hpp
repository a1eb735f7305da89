#pragma once
// Writing vgyro's JSON files (sessions, remembered column mappings): lists of numbers.

#include <QJsonArray>
#include <vector>

namespace vgyro::ui {

inline QJsonArray jsonArray(const std::vector<double>& values) {
    QJsonArray array;
    for (const double v : values) {
        array.append(v);
    }
    return array;
}

} // namespace vgyro::ui
