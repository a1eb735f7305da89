#pragma once
// What a time plot needs to know about a long series before it can draw it: the bounds of its
// finite samples and a min/max envelope (the lowest and highest finite sample of every
// kEnvelopeBin samples, in time order). Computing it scans every sample, so for full-length
// series it is done where the series is made (the loader's and the fusion worker's threads),
// never on the GUI thread; the summary is immutable and shared like the series itself.
// The envelope names its samples by their offsets in their bin, and the plots read their x and
// y from the view that was summarised (the same bits: an error view subtracts per read as the
// summary did): 2 bytes per bin instead of two stored points (32), about 270 kB instead of
// 4.3 MB per series of a 12 h recording at 200 Hz.

#include "core/pipeline/series_view.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace vgyro {

// The smallest rectangle holding every finite sample; empty when there is none.
struct SeriesBounds {
    double minX = 0.0;
    double maxX = 0.0;
    double minY = 0.0;
    double maxY = 0.0;
    bool empty = true;
};

// A bin's lowest and highest finite sample (x and y finite) as offsets from the bin's first
// sample, the earlier first; both the same offset when one sample is both (or the only one).
struct EnvelopeBin {
    static constexpr std::uint8_t kNoSample = 0xFF; // no finite sample in the bin
    std::uint8_t earlier = kNoSample;
    std::uint8_t later = kNoSample;
    bool empty() const { return earlier == kNoSample; }
};

struct SeriesSummary {
    static constexpr std::ptrdiff_t kEnvelopeBin = 64;
    static_assert(kEnvelopeBin <= EnvelopeBin::kNoSample, "every offset is below the sentinel");
    // The samples of consecutive bins lie 512 bytes or more apart (a gyro's row of a recording:
    // 3 kB), beyond what the hardware prefetcher follows, so a drawing that reads them from the
    // view waits for memory at every bin unless it asks for the bin this many bins on (the 12 h
    // open's 22 full-view curve draws: 0.39 s of the GUI thread without, 0.16 s with).
    static constexpr std::ptrdiff_t kReadAheadBins = 32;
    SeriesBounds bounds;
    // Bin b: samples [b * kEnvelopeBin, (b + 1) * kEnvelopeBin) of the summarised view, the
    // last one partial; every bin has an entry.
    std::vector<EnvelopeBin> envelope;

    // True when the envelope has the bins of a view of `count` samples: only then may its
    // offsets index that view.
    bool envelopeCovers(std::ptrdiff_t count) const {
        return static_cast<std::ptrdiff_t>(envelope.size()) ==
               (count + kEnvelopeBin - 1) / kEnvelopeBin;
    }
    // Calls visit(i) with the index i of every envelope sample in [first, end), ascending,
    // touching only the bins that overlap it; `view` is the summarised one.
    template <typename Visit>
    void forEachEnvelopeSample(const SeriesView& view, std::ptrdiff_t first, std::ptrdiff_t end,
                               const Visit& visit) const {
        const auto bins = static_cast<std::ptrdiff_t>(envelope.size());
        const std::ptrdiff_t lastBin = std::min(bins, (end + kEnvelopeBin - 1) / kEnvelopeBin);
        for (std::ptrdiff_t bin = std::max<std::ptrdiff_t>(first, 0) / kEnvelopeBin; bin < lastBin;
             ++bin) {
            // Here, not in a helper: GCC 12 finds a function that only prefetches to have no
            // effect and drops its calls.
            if (bin + kReadAheadBins < lastBin &&
                !envelope[static_cast<std::size_t>(bin + kReadAheadBins)].empty()) {
                const EnvelopeBin& ahead = envelope[static_cast<std::size_t>(bin + kReadAheadBins)];
                const std::ptrdiff_t aheadStart = (bin + kReadAheadBins) * kEnvelopeBin;
                for (const std::uint8_t offset : {ahead.earlier, ahead.later}) {
                    const std::ptrdiff_t i = aheadStart + offset;
                    if (view.x.values != nullptr) { // a uniform axis is computed
                        __builtin_prefetch(view.x.values + i);
                    }
                    if (view.yFloat != nullptr) {
                        __builtin_prefetch(view.yFloat + i * view.yStride);
                    } else {
                        __builtin_prefetch(view.y + i * view.yStride);
                    }
                    if (view.subtrahend != nullptr) {
                        __builtin_prefetch(view.subtrahend + i);
                    }
                }
            }
            const EnvelopeBin& extremes = envelope[static_cast<std::size_t>(bin)];
            if (extremes.empty()) {
                continue;
            }
            const std::ptrdiff_t earlier = bin * kEnvelopeBin + extremes.earlier;
            const std::ptrdiff_t later = bin * kEnvelopeBin + extremes.later;
            if (earlier >= first && earlier < end) {
                visit(earlier);
            }
            if (later != earlier && later >= first && later < end) {
                visit(later);
            }
        }
    }
    // The index of the last envelope sample before sample i, or -1 when there is none.
    std::ptrdiff_t envelopeSampleBefore(std::ptrdiff_t i) const;
    // The index of the first envelope sample at or after sample i, or -1 when there is none.
    std::ptrdiff_t envelopeSampleFrom(std::ptrdiff_t i) const;
};

using SeriesSummaryPtr = std::shared_ptr<const SeriesSummary>;

// The bounds of the finite samples of `view` (a sample counts when its x and y are finite).
SeriesBounds finiteBounds(const SeriesView& view);

SeriesSummaryPtr summarize(const SeriesView& view);

// The summary of a series made as it is written (a filter's output block by block), so it is
// ready right after the last block: extend() with the samples known up to each block's end,
// then take(). Every end but the series' own is a multiple of kEnvelopeBin, so the bins are
// those of summarize(view), and so are the bits (min and max do not depend on the order).
class SummaryBuilder {
public:
    explicit SummaryBuilder(const SeriesView& view);
    // Summarises the samples from the last end to `end` (at most view.count); throws
    // std::invalid_argument when end splits a bin or goes back.
    void extend(std::ptrdiff_t end);
    std::ptrdiff_t end() const { return end_; }
    // The summary of the samples up to end(); the builder is spent.
    SeriesSummaryPtr take();

private:
    SeriesView view_;
    std::ptrdiff_t end_ = 0;
    std::shared_ptr<SeriesSummary> summary_;
    SeriesBounds bounds_;
};
// Of values over the time stamps timeS (the same length).
SeriesSummaryPtr summarize(const TimeAxis& timeS, const Eigen::VectorXd& values);
// One summary per row of the N x K matrix `rows` over the K time stamps timeS.
std::vector<SeriesSummaryPtr> summarizeRows(const TimeAxis& timeS, const Eigen::MatrixXd& rows);

} // namespace vgyro
