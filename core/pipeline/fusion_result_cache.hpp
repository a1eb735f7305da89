#pragma once
// Recent fusion results by everything that determines them, so that moving back to a recent
// q_omega shows its picture without filtering again. Bounded: at most maxEntries results and
// maxBytes of the series they keep alive (each distinct buffer counted once: results of one
// revision share the differencing model and the reference; errors are views, not stored, and
// a reference that is the recording's own column is not counted); the least
// recently used go first, the newest always stays (it is the one on screen). One recording at
// a time: a result of another recording drops the others (a reload makes a new recording, so
// they could never be asked for again). Used from one thread (the GUI's).

#include "core/pipeline/fusion_result.hpp"

#include <cstddef>
#include <list>

namespace vgyro {

// True when a and b give the same result: the same recording (identity: recordings are
// immutable), the same dataRevision (which stands for the array model and the filter options:
// FusionRequest's contract is that it changes whenever they change), and equal reference,
// q_omega (exactly), adaptive model and statistics span.
bool sameFusionInputs(const FusionRequest& a, const FusionRequest& b);

class FusionResultCache {
public:
    // 16 results: the positions of a slow drag and its way back. 256 MB: an hour of six gyros
    // at 200 Hz holds about 23 MB shared by all q_omega (the differencing and the adaptive
    // model's series) and 6.2 MB per q_omega (the direct estimate), so 16 fit; a 12 h
    // recording keeps only the newest (its memory target is 1.5 times the data).
    static constexpr std::size_t kMaxEntries = 16;
    static constexpr std::size_t kMaxBytes = std::size_t{256} << 20;

    explicit FusionResultCache(std::size_t maxEntries = kMaxEntries,
                               std::size_t maxBytes = kMaxBytes);

    // The result of a request with the same inputs (sameFusionInputs), now the most recently
    // used; null when there is none.
    FusionResultPtr find(const FusionRequest& request);
    // Adds (or refreshes) a computed result as the most recently used, then evicts the least
    // recently used while over a bound.
    void insert(FusionResultPtr result);
    void clear();

    std::size_t size() const { return entries_.size(); }
    // Bytes the entries keep alive, each distinct buffer once.
    std::size_t bytes() const { return bytes_; }

private:
    void evictOverBounds();
    std::size_t countBytes() const;

    std::size_t maxEntries_;
    std::size_t maxBytes_;
    std::list<FusionResultPtr> entries_; // most recently used first
    std::size_t bytes_ = 0;
};

} // namespace vgyro
