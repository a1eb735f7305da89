#include "ui/live/replay_worker.hpp"

#include "core/io/csv_reader.hpp"
#include "core/io/mat_file.hpp"
#include "ui/live/stream_decoder.hpp"

#include <QFile>
#include <QFileInfo>
#include <cmath>
#include <limits>
#include <span>
#include <stdexcept>
#include <utility>

namespace vgyro::ui {
namespace {

// Bytes read from a raw capture per step.
constexpr qint64 kRawChunkBytes = 64 * 1024;

// A raw byte capture, decoded chunk by chunk.
class RawCaptureFeed : public ReplayFeed {
public:
    RawCaptureFeed(const QString& path, const FrameFormat& format, double nominalFsHz)
        : file_(path)
        , decoder_(format, nominalFsHz, StreamDecoder::Clock::now())
        , chunk_(static_cast<std::size_t>(kRawChunkBytes)) {
        if (!file_.open(QIODevice::ReadOnly)) {
            throw std::runtime_error("cannot open " + path.toStdString() + ": " +
                                     file_.errorString().toStdString());
        }
    }

    std::optional<LiveBlock> next() override {
        while (decoder_.pendingSampleCount() == 0 && !atEnd_) {
            const qint64 count = file_.read(reinterpret_cast<char*>(chunk_.data()), kRawChunkBytes);
            if (count < 0) {
                throw std::runtime_error("reading " + file_.fileName().toStdString() +
                                         " failed: " + file_.errorString().toStdString());
            }
            const auto now = StreamDecoder::Clock::now();
            if (count == 0) {
                decoder_.finish(now);
                atEnd_ = true;
            } else {
                decoder_.feed(std::span(chunk_.data(), static_cast<std::size_t>(count)), now);
            }
        }
        if (decoder_.pendingSampleCount() == 0) {
            return std::nullopt;
        }
        return decoder_.takeBlock();
    }

    LiveCounters takeCountIncrements() override { return decoder_.takeCountIncrements(); }

private:
    QFile file_;
    StreamDecoder decoder_;
    std::vector<std::uint8_t> chunk_;
    bool atEnd_ = false;
};

// A whole recording, handed over as one block (its arrays are moved, not copied).
class RecordingFeed : public ReplayFeed {
public:
    explicit RecordingFeed(const QString& path) {
        const std::string file = path.toStdString();
        Recording recording = QFileInfo(path).suffix().toLower() == QLatin1String("mat")
                                  ? readMatFile(file, {}).recording
                                  : readCsvFile(file, {}).recording;
        block_.emplace();
        block_->sampleIndex.resize(static_cast<std::size_t>(recording.sampleCount()));
        for (std::size_t k = 0; k < block_->sampleIndex.size(); ++k) {
            block_->sampleIndex[k] = k;
        }
        block_->timeS = std::move(recording.timeS).intoValues();
        block_->ratesDps = std::move(recording.ratesDps);
        block_->referenceDps = std::move(recording.referenceDps);
        pendingCounts_.bytes = static_cast<std::uint64_t>(QFileInfo(path).size());
    }

    std::optional<LiveBlock> next() override {
        std::optional<LiveBlock> block = std::move(block_);
        block_.reset();
        return block;
    }

    // The whole file is read at once: its bytes count then.
    LiveCounters takeCountIncrements() override { return std::exchange(pendingCounts_, {}); }

private:
    std::optional<LiveBlock> block_;
    LiveCounters pendingCounts_;
};

LiveBlock sliceOf(const LiveBlock& block, Eigen::Index begin, Eigen::Index count) {
    LiveBlock slice;
    slice.timeS = block.timeS.segment(begin, count);
    slice.ratesDps = block.ratesDps.middleCols(begin, count);
    if (block.referenceDps) {
        slice.referenceDps = block.referenceDps->segment(begin, count);
    }
    const auto first = block.sampleIndex.begin() + begin;
    slice.sampleIndex.assign(first, first + count);
    for (const LiveSegmentStart& start : block.segmentStarts) {
        if (start.sample >= begin && start.sample < begin + count) {
            LiveSegmentStart shifted = start;
            shifted.sample -= begin;
            slice.segmentStarts.push_back(shifted);
        }
    }
    slice.arrival = std::chrono::steady_clock::now();
    return slice;
}

} // namespace

ReplayWorker::ReplayWorker(ReplayLiveSource& source, ReplaySettings settings)
    : source_(source)
    , settings_(std::move(settings))
    , timer_(this) {
    timer_.setTimerType(Qt::PreciseTimer);
    // As fast as possible: a short pause whenever the consumer is behind.
    timer_.setInterval(settings_.speed == 0.0 ? std::chrono::milliseconds(1)
                                              : ReplayLiveSource::kTickInterval);
    connect(&timer_, &QTimer::timeout, this, &ReplayWorker::tick);
}

ReplayWorker::~ReplayWorker() = default;

void ReplayWorker::begin() {
    source_.setState(LiveSource::State::Connecting,
                     QStringLiteral("opening %1").arg(settings_.filePath));
    try {
        if (source_.resolvedKind() == ReplaySettings::FileKind::RawCapture) {
            feed_ = std::make_unique<RawCaptureFeed>(settings_.filePath, settings_.frameFormat,
                                                     settings_.nominalFsHz);
        } else {
            feed_ = std::make_unique<RecordingFeed>(settings_.filePath);
        }
    } catch (const std::exception& error) {
        source_.setState(LiveSource::State::Failed,
                         QStringLiteral("cannot replay: %1").arg(error.what()));
        return;
    }
    startedAt_ = std::chrono::steady_clock::now();
    source_.setState(LiveSource::State::Running, source_.description());
    timer_.start();
}

void ReplayWorker::tick() {
    try {
        bool more = true;
        if (settings_.speed == 0.0) {
            const Eigen::Index room = LiveSource::maxQueuedSamples() / 2;
            while (more && source_.queuedSampleCount() < room) {
                more = release(std::numeric_limits<double>::infinity(),
                               ReplayLiveSource::kMaxBlockSamples);
            }
        } else {
            const double elapsedS =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - startedAt_)
                    .count();
            const double limitS = firstTimeS_.value_or(0.0) + elapsedS * settings_.speed;
            more = release(limitS, std::numeric_limits<Eigen::Index>::max());
        }
        // Frames count as they are played, like the samples: a recording is decoded whole
        // when it is read, a capture a chunk ahead.
        LiveCounters counts = feed_->takeCountIncrements();
        counts.frames = samplesReleased_ - samplesCounted_;
        samplesCounted_ = samplesReleased_;
        source_.addCounts(counts);
        if (!more) {
            finish();
        }
    } catch (const std::exception& error) {
        timer_.stop();
        source_.setState(LiveSource::State::Failed,
                         QStringLiteral("replay stopped: %1").arg(error.what()));
    }
}

bool ReplayWorker::release(double timeLimitS, Eigen::Index maxSamples) {
    Eigen::Index released = 0;
    while (released < maxSamples) {
        if (position_ == current_.sampleCount()) {
            std::optional<LiveBlock> next = feed_->next();
            if (!next) {
                return false;
            }
            current_ = std::move(*next);
            position_ = 0;
            if (!firstTimeS_ && current_.sampleCount() > 0) {
                firstTimeS_ = current_.timeS[0];
                timeLimitS = std::max(timeLimitS, *firstTimeS_); // the first sample is due now
            }
            continue;
        }
        // A board reset restarts the time: a slice ends before the next segment, and a new
        // segment is paced from its own first sample, due now.
        bool startsSegment = false;
        Eigen::Index segmentEnd = current_.sampleCount();
        for (const LiveSegmentStart& start : current_.segmentStarts) {
            if (start.sample == position_) {
                startsSegment = true;
            } else if (start.sample > position_) {
                segmentEnd = start.sample;
                break;
            }
        }
        if (startsSegment && settings_.speed != 0.0) {
            firstTimeS_ = current_.timeS[position_];
            startedAt_ = std::chrono::steady_clock::now();
            timeLimitS = *firstTimeS_;
        }
        Eigen::Index end = position_;
        const Eigen::Index endMax =
            position_ + std::min({segmentEnd - position_, ReplayLiveSource::kMaxBlockSamples,
                                  maxSamples - released});
        while (end < endMax && current_.timeS[end] <= timeLimitS) {
            ++end;
        }
        if (end == position_) {
            return true; // the next sample is not due yet
        }
        LiveBlock slice = sliceOf(current_, position_, end - position_);
        released += end - position_;
        samplesReleased_ += static_cast<std::uint64_t>(end - position_);
        position_ = end;
        source_.publish(std::move(slice));
    }
    return true;
}

void ReplayWorker::finish() {
    timer_.stop();
    source_.setState(LiveSource::State::Finished,
                     QStringLiteral("replay of %1 finished: %2 samples")
                         .arg(QFileInfo(settings_.filePath).fileName())
                         .arg(samplesReleased_));
}

} // namespace vgyro::ui
