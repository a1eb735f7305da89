#pragma once
// A live source the test feeds by hand: publish() hands a block on at once, as the serial and
// replay sources do from their threads.

#include "ui/live/live_source.hpp"

namespace vgyro::test {

class HandFedSource : public ui::LiveSource {
public:
    void start() override {}
    void stop() override {}
    QString description() const override { return QStringLiteral("hand-fed"); }
    using ui::LiveSource::publish;
};

} // namespace vgyro::test
