#include "ui/live/stream_decoder.hpp"

#include "core/io/text_format.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vgyro::ui {
namespace {

TimeBase chooseTimeBase(const FrameFormat& format, double nominalFsHz) {
    if (!std::isfinite(nominalFsHz) || nominalFsHz < 0.0) {
        throw std::invalid_argument("the nominal sample rate must be 0 (unknown) or a positive "
                                    "number of Hz, not " +
                                    shortestNumberText(nominalFsHz));
    }
    if (format.hasTime) {
        return TimeBase::DeviceTime;
    }
    return nominalFsHz > 0.0 ? TimeBase::SampleIndex : TimeBase::Arrival;
}

} // namespace

StreamDecoder::StreamDecoder(const FrameFormat& format, double nominalFsHz, Clock::time_point start)
    : parser_(format)
    , nominalFsHz_(nominalFsHz)
    , timeBase_(chooseTimeBase(format, nominalFsHz))
    , start_(start)
    , newestArrival_(start) {}

std::string StreamDecoder::timeBaseDescription() const {
    switch (timeBase_) {
    case TimeBase::DeviceTime:
        return "device time stamps [s]";
    case TimeBase::SampleIndex:
        return "sample index / " + shortestNumberText(nominalFsHz_) + " Hz";
    case TimeBase::Arrival:
        return "arrival time [s since connecting], spread evenly over each read";
    }
    return {};
}

void StreamDecoder::feed(std::span<const std::uint8_t> bytes, Clock::time_point arrival) {
    const Eigen::Index firstNew = pending_.sampleCount();
    parser_.feed(bytes, pending_);
    stampNewSamples(firstNew, arrival);
}

void StreamDecoder::finish(Clock::time_point arrival) {
    const Eigen::Index firstNew = pending_.sampleCount();
    parser_.finish(pending_);
    stampNewSamples(firstNew, arrival);
}

void StreamDecoder::breakOff(double gapS, Clock::time_point reopenedAt) {
    parser_.breakOff();
    pendingGapS_ = pendingGapS() + gapS;
    // Arrival times: the first read after the reopen spreads its samples from the reopen
    // on, not over the gap.
    previousArrivalS_ =
        std::max(previousArrivalS_, std::chrono::duration<double>(reopenedAt - start_).count());
}

void StreamDecoder::stampNewSamples(Eigen::Index firstNew, Clock::time_point arrival) {
    newestArrival_ = std::max(newestArrival_, arrival);
    const double arrivalS = std::chrono::duration<double>(arrival - start_).count();
    const Eigen::Index newCount = pending_.sampleCount() - firstNew;
    if (pendingGapS_ && newCount > 0) {
        pendingReopens_.emplace_back(static_cast<std::size_t>(firstNew), *pendingGapS_);
        pendingGapS_.reset();
    }
    for (Eigen::Index j = 0; j < newCount; ++j) {
        const auto k = static_cast<std::size_t>(firstNew + j);
        double timeS = 0.0;
        switch (timeBase_) {
        case TimeBase::DeviceTime:
            timeS = pending_.deviceTimeS[k];
            break;
        case TimeBase::SampleIndex:
            timeS = static_cast<double>(pending_.sampleIndex[k]) / nominalFsHz_;
            break;
        case TimeBase::Arrival: {
            // The samples completed by this read arrived between the previous read and
            // this one; kept strictly increasing should the clock not have moved.
            const double fraction = static_cast<double>(j + 1) / static_cast<double>(newCount);
            timeS = previousArrivalS_ + fraction * (arrivalS - previousArrivalS_);
            timeS = std::max(timeS, std::nextafter(lastTimeS_, HUGE_VAL));
            lastTimeS_ = timeS;
            break;
        }
        }
        pendingTimeS_.push_back(timeS);
    }
    previousArrivalS_ = std::max(previousArrivalS_, arrivalS);
}

LiveBlock StreamDecoder::takeBlock() {
    LiveBlock block;
    block.arrival = newestArrival_;
    const Eigen::Index count = pending_.sampleCount();
    block.ratesDps = pending_.ratesDps();
    block.timeS = Eigen::Map<const Eigen::VectorXd>(pendingTimeS_.data(), count);
    if (parser_.format().hasReference) {
        block.referenceDps = Eigen::Map<const Eigen::VectorXd>(pending_.referenceDps.data(), count);
    }
    block.sampleIndex = pending_.sampleIndex;
    const auto startAt = [&](std::size_t sample, SegmentCause cause, double gapS) {
        block.segmentStarts.push_back({static_cast<Eigen::Index>(sample),
                                       sample > 0 ? pendingTimeS_[sample - 1] : lastTakenTimeS_,
                                       cause, gapS});
    };
    // Both lists are in sample order; after a breakOff the parser sees no board reset at the
    // reopen's sample, so the merged starts are strictly increasing.
    auto reopen = pendingReopens_.begin();
    for (const std::size_t reset : pending_.segmentStarts) {
        for (; reopen != pendingReopens_.end() && reopen->first < reset; ++reopen) {
            startAt(reopen->first, SegmentCause::PortReopened, reopen->second);
        }
        startAt(reset, SegmentCause::BoardReset, 0.0);
    }
    for (; reopen != pendingReopens_.end(); ++reopen) {
        startAt(reopen->first, SegmentCause::PortReopened, reopen->second);
    }
    pendingReopens_.clear();
    if (count > 0) {
        lastTakenTimeS_ = pendingTimeS_.back();
    }
    pending_.clear();
    pendingTimeS_.clear();
    return block;
}

LiveCounters StreamDecoder::takeCountIncrements() {
    const FrameParserStats& now = parser_.stats();
    LiveCounters increment;
    increment.bytes = now.bytesIn - countedStats_.bytesIn;
    increment.frames = now.framesOk - countedStats_.framesOk;
    increment.badFrames = (now.badFrames + now.overlongLines) -
                          (countedStats_.badFrames + countedStats_.overlongLines);
    increment.checksumFailures = now.checksumFailures - countedStats_.checksumFailures;
    increment.droppedSamples = now.droppedSamples - countedStats_.droppedSamples;
    countedStats_ = now;
    return increment;
}

} // namespace vgyro::ui
