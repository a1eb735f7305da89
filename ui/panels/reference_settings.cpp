#include "ui/panels/reference_settings.hpp"

#include <QStringList>
#include <stdexcept>

namespace vgyro::ui {
namespace {

const QStringList kModeNames = {QStringLiteral("column"), QStringLiteral("none"),
                                QStringLiteral("constant"), QStringLiteral("sine"),
                                QStringLiteral("fitted-sine")};

} // namespace

QString referenceModeName(ReferenceMode mode) {
    return kModeNames.at(static_cast<int>(mode));
}

ReferenceMode referenceModeFromName(const QString& name) {
    const qsizetype index = kModeNames.indexOf(name);
    if (index < 0) {
        throw std::invalid_argument("unknown reference mode '" + name.toStdString() +
                                    "', expected one of " +
                                    kModeNames.join(QStringLiteral(", ")).toStdString());
    }
    return static_cast<ReferenceMode>(index);
}

} // namespace vgyro::ui
