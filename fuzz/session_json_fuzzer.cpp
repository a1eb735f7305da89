// The session JSON reader (ui/session, Qt Core only) on arbitrary bytes: only JsonFieldError
// may leave sessionFromJson(), and a session it accepts must write and read back to the
// same settings (a saved session reopens as it was).

#include "fuzz/fuzz_input.hpp"
#include "ui/session/session.hpp"

#include <QByteArray>
#include <QString>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace vgyro::ui;
    // Relative paths are tried against a folder that does not exist: nothing is read.
    const QString directory = QStringLiteral("/nonexistent-vgyro-fuzz");
    const QByteArray json(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
    Session session;
    try {
        session = sessionFromJson(json, QStringLiteral("fuzz.json"), directory);
    } catch (const vgyro::ui::JsonFieldError&) {
        return 0;
    }
    Session back;
    try {
        back = sessionFromJson(sessionToJson(session, directory), QStringLiteral("back.json"),
                               directory);
    } catch (const vgyro::ui::JsonFieldError& error) {
        std::fprintf(stderr, "%s\n", error.what());
        vgyro::fuzz::invariantFailed("an accepted session reads back");
    }
    if (back.origin.has_value() != session.origin.has_value() || !(back.live == session.live) ||
        !(back.adaptive == session.adaptive) || back.qOmega != session.qOmega ||
        back.referenceMode != session.referenceMode ||
        back.array.arwDegPerSqrtHour != session.array.arwDegPerSqrtHour ||
        back.comparedGyro != session.comparedGyro) {
        vgyro::fuzz::invariantFailed("sessionFromJson(sessionToJson(s)) == s");
    }
    return 0;
}
