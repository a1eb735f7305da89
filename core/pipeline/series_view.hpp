#pragma once
// A read-only view of one x/y series inside result data that someone else owns, so the plots
// draw straight from the published (immutable) results without copying them per repaint.

#include "core/model/time_axis.hpp"

#include <cstddef>
#include <memory>
#include <vector>

namespace vgyro {

struct SeriesView {
    // Keeps the arrays alive for as long as the view (e.g. the shared result object).
    std::shared_ptr<const void> keepAlive;
    AxisRef x;                 // count values, ascending for a time or frequency axis
    const double* y = nullptr; // count values, yStride apart
    std::ptrdiff_t count = 0;
    // Distance between consecutive y values: 1 for a plain array, N for one row of a
    // column-major N x K matrix (the gyro rates of a Recording).
    std::ptrdiff_t yStride = 1;
    // When set, count values (1 apart) subtracted from the y values: a difference such as a
    // gyro's error against the reference, shown without a stored copy of it (the same bits
    // as the stored difference: one subtraction per value either way).
    const double* subtrahend = nullptr;
    // When set instead of y: float32 y values (yStride apart, no subtrahend), such as the
    // adaptive model's effective q_omega.
    const float* yFloat = nullptr;

    double xAt(std::ptrdiff_t i) const { return x(i); }
    double yAt(std::ptrdiff_t i) const {
        if (yFloat != nullptr) {
            return static_cast<double>(yFloat[i * yStride]);
        }
        return subtrahend ? y[i * yStride] - subtrahend[i] : y[i * yStride];
    }
    // A view of float32 values over x.
    static SeriesView ofFloats(std::shared_ptr<const void> keepAlive, const AxisRef& x,
                               const float* values, std::ptrdiff_t count);
    bool empty() const { return count <= 0; }
    // True when `at` lies within the first and last x (an ascending x).
    bool spans(double at) const { return count > 0 && at >= x(0) && at <= x(count - 1); }

    // A view that owns copies of two equally long vectors (for small data such as Bode or
    // Allan curves); throws std::invalid_argument when the lengths differ.
    static SeriesView owning(std::vector<double> x, std::vector<double> y);
};

// Index of the sample whose x is nearest to `at` among the ascending x(0) .. x(count - 1),
// found by binary search; -1 when count is 0.
std::ptrdiff_t nearestSampleIndex(const AxisRef& x, std::ptrdiff_t count, double at);

} // namespace vgyro
