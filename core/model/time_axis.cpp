#include "core/model/time_axis.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace vgyro {

namespace {

// Binary search for the first index whose x fails `before` (x ascending).
template <typename Before>
std::ptrdiff_t partitionIndex(const AxisRef& x, std::ptrdiff_t count, const Before& before) {
    std::ptrdiff_t first = 0;
    while (count > 0) {
        const std::ptrdiff_t half = count / 2;
        if (before(x(first + half))) {
            first += half + 1;
            count -= half + 1;
        } else {
            count = half;
        }
    }
    return first;
}

// True when every stamp is the rule's to the bit.
bool followsRule(const Eigen::VectorXd& stampsS, const AxisRef& rule) {
    return (stampsS.array() == Eigen::ArrayXd::NullaryExpr(stampsS.size(), rule)).all();
}

// fsHz rounded to 12 significant digits: a rate estimated from rounded stamps (1 / the median
// step) is a few ulps off the rate the stamps were written from.
double roundedRate(double fsHz) {
    const double scale = std::pow(10.0, 11 - std::floor(std::log10(fsHz)));
    return std::round(fsHz * scale) / scale;
}

} // namespace

std::ptrdiff_t lowerBoundIndex(const AxisRef& x, std::ptrdiff_t count, double at) {
    return partitionIndex(x, count, [at](double v) { return v < at; });
}

std::ptrdiff_t upperBoundIndex(const AxisRef& x, std::ptrdiff_t count, double at) {
    return partitionIndex(x, count, [at](double v) { return !(at < v); });
}

TimeAxis::TimeAxis(Eigen::VectorXd stampsS)
    : stored_(std::move(stampsS)) {}

TimeAxis TimeAxis::uniform(Eigen::Index count, double fsHz, double firstIndex) {
    if (count < 0 || !(fsHz > 0.0) || !std::isfinite(fsHz) ||
        firstIndex != std::floor(firstIndex)) {
        throw std::invalid_argument("uniform time axis: " + std::to_string(count) + " samples at " +
                                    std::to_string(fsHz) + " Hz from index " +
                                    std::to_string(firstIndex));
    }
    TimeAxis axis;
    axis.uniform_ = true;
    axis.count_ = count;
    axis.rule_ = AxisRef(firstIndex, fsHz);
    return axis;
}

bool TimeAxis::compact(double fsHz) {
    // Whole first indices below 2^52 are exact, and so is every firstIndex + k after them.
    constexpr double kLargestFirstIndex = 4503599627370496.0;
    if (uniform_ || stored_.size() == 0 || !(fsHz > 0.0) || !std::isfinite(fsHz)) {
        return uniform_;
    }
    for (const double rateHz : {fsHz, roundedRate(fsHz)}) {
        const double firstIndex = std::round(stored_[0] * rateHz);
        if (std::abs(firstIndex) < kLargestFirstIndex &&
            followsRule(stored_, AxisRef(firstIndex, rateHz))) {
            *this = uniform(stored_.size(), rateHz, firstIndex);
            return true;
        }
    }
    return false;
}

TimeAxis TimeAxis::segment(Eigen::Index first, Eigen::Index count) const {
    if (first < 0 || count < 0 || first + count > size()) {
        throw std::out_of_range("time axis: stamps " + std::to_string(first) + " + " +
                                std::to_string(count) + " of " + std::to_string(size()));
    }
    if (uniform_) {
        return uniform(count, rule_.rateHz, rule_.firstIndex + static_cast<double>(first));
    }
    return TimeAxis(Eigen::VectorXd(stored_.segment(first, count)));
}

Eigen::VectorXd TimeAxis::values() const {
    if (!uniform_) {
        return stored_;
    }
    return Eigen::VectorXd::NullaryExpr(count_, rule_);
}

Eigen::VectorXd TimeAxis::intoValues() && {
    return uniform_ ? values() : std::move(stored_);
}

const Eigen::VectorXd& TimeAxis::valuesIn(Eigen::VectorXd& scratch) const {
    if (!uniform_) {
        return stored_;
    }
    scratch = values();
    return scratch;
}

bool TimeAxis::isNonDecreasing() const {
    return uniform_ || std::is_sorted(stored_.begin(), stored_.end());
}

double TimeAxis::maxAbsS() const {
    if (size() == 0) {
        return 0.0;
    }
    if (uniform_) {
        return std::max(std::abs((*this)(0)), std::abs((*this)(count_ - 1)));
    }
    return stored_.array().abs().maxCoeff<Eigen::PropagateNaN>();
}

bool TimeAxis::allFinite() const {
    return uniform_ ? std::isfinite(maxAbsS()) : stored_.allFinite();
}

bool TimeAxis::operator==(const TimeAxis& other) const {
    if (size() != other.size()) {
        return false;
    }
    for (Eigen::Index k = 0; k < size(); ++k) {
        if (!((*this)(k) == other(k))) {
            return false;
        }
    }
    return true;
}

} // namespace vgyro
