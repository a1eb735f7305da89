#include "core/pipeline/fusion_result_cache.hpp"

#include <algorithm>
#include <stdexcept>
#include <unordered_set>

namespace vgyro {

namespace {

// Adds the bytes of each buffer not seen before.
class DistinctBytes {
public:
    template <typename Matrix> void add(const std::shared_ptr<const Matrix>& series) {
        if (series && seen_.insert(series.get()).second) {
            total_ += static_cast<std::size_t>(series->size()) * sizeof(typename Matrix::Scalar);
        }
    }
    void add(const SeriesSummaryPtr& summary) {
        if (summary && seen_.insert(summary.get()).second) {
            total_ += summary->envelope.size() * sizeof(EnvelopeBin);
        }
    }
    void add(const FusionResult& r) {
        // A reference that is the recording's own column is the recording's memory, which
        // the cache does not hold alone.
        const Recording& recording = *r.request.recording;
        if (recording.referenceDps) {
            seen_.insert(&*recording.referenceDps);
        }
        for (const auto* series :
             {&r.directDps, &r.differencingDps, &r.referenceDps, &r.adaptiveDps}) {
            add(*series);
        }
        add(r.adaptiveQOmegaDegH);
        const FusionSummaries& s = r.summaries;
        for (const SeriesSummaryPtr* summary :
             {&s.directDps, &s.differencingDps, &s.referenceDps, &s.directErrorDps,
              &s.differencingErrorDps, &s.adaptiveDps, &s.adaptiveQOmegaDegH,
              &s.adaptiveErrorDps}) {
            add(*summary);
        }
        for (const SeriesSummaryPtr& summary : s.gyroErrorsDps) {
            add(summary);
        }
    }
    std::size_t total() const { return total_; }

private:
    std::unordered_set<const void*> seen_;
    std::size_t total_ = 0;
};

} // namespace

bool sameFusionInputs(const FusionRequest& a, const FusionRequest& b) {
    return a.recording == b.recording && a.dataRevision == b.dataRevision &&
           a.reference == b.reference && a.qOmega == b.qOmega && a.adaptive == b.adaptive &&
           a.statisticsSpan == b.statisticsSpan;
}

FusionResultCache::FusionResultCache(std::size_t maxEntries, std::size_t maxBytes)
    : maxEntries_(maxEntries)
    , maxBytes_(maxBytes) {
    if (maxEntries_ == 0) {
        throw std::invalid_argument("a fusion result cache needs room for at least 1 entry");
    }
}

FusionResultPtr FusionResultCache::find(const FusionRequest& request) {
    const auto found = std::find_if(entries_.begin(), entries_.end(), [&](const auto& entry) {
        return sameFusionInputs(entry->request, request);
    });
    if (found == entries_.end()) {
        return nullptr;
    }
    entries_.splice(entries_.begin(), entries_, found);
    return entries_.front();
}

void FusionResultCache::insert(FusionResultPtr result) {
    if (!result) {
        return;
    }
    if (!entries_.empty() && entries_.front()->request.recording != result->request.recording) {
        entries_.clear();
    }
    std::erase_if(entries_, [&](const auto& entry) {
        return sameFusionInputs(entry->request, result->request);
    });
    entries_.push_front(std::move(result));
    evictOverBounds();
}

void FusionResultCache::clear() {
    entries_.clear();
    bytes_ = 0;
}

std::size_t FusionResultCache::countBytes() const {
    DistinctBytes bytes;
    for (const FusionResultPtr& entry : entries_) {
        bytes.add(*entry);
    }
    return bytes.total();
}

void FusionResultCache::evictOverBounds() {
    while (entries_.size() > maxEntries_) {
        entries_.pop_back();
    }
    bytes_ = countBytes();
    while (bytes_ > maxBytes_ && entries_.size() > 1) {
        entries_.pop_back();
        bytes_ = countBytes();
    }
}

} // namespace vgyro
