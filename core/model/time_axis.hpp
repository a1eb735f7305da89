#pragma once
// The K ascending time stamps [s] of a recording. A uniformly sampled recording's stamps
// t_k = (firstIndex + k) / fsHz are kept as that rule (a few bytes instead of 8 K: 69 MB for
// 12 h at 200 Hz) when every stamp has exactly the bits the rule gives, so nothing read from
// the axis changes; any other axis keeps its values.

#include <Eigen/Core>
#include <cstddef>

namespace vgyro {

// Where a series reads its x from, without owning it: stored values, or the uniform rule.
struct AxisRef {
    AxisRef() = default;
    // Implicit: a plain array of x values is an axis.
    AxisRef(const double* storedValues)
        : values(storedValues) {}
    AxisRef(double first, double rate)
        : firstIndex(first)
        , rateHz(rate) {}

    double operator()(std::ptrdiff_t i) const {
        return values != nullptr ? values[i] : (firstIndex + static_cast<double>(i)) / rateHz;
    }
    bool operator==(const AxisRef&) const = default;

    const double* values = nullptr;
    double firstIndex = 0.0;
    double rateHz = 1.0;
};

// The first index in [0, count) whose x is >= at (count when none), as std::lower_bound on an
// ascending axis; and the first whose x is > at, as std::upper_bound.
std::ptrdiff_t lowerBoundIndex(const AxisRef& x, std::ptrdiff_t count, double at);
std::ptrdiff_t upperBoundIndex(const AxisRef& x, std::ptrdiff_t count, double at);

class TimeAxis {
public:
    TimeAxis() = default;
    // Stored stamps (implicit: any vector of stamps is a time axis).
    TimeAxis(Eigen::VectorXd stampsS);
    template <typename Derived>
    TimeAxis(const Eigen::DenseBase<Derived>& stampsS)
        : stored_(stampsS) {}
    // t_k = (firstIndex + k) / fsHz for k = 0 .. count - 1; firstIndex a whole number.
    static TimeAxis uniform(Eigen::Index count, double fsHz, double firstIndex = 0.0);
    // Keeps the stamps as the uniform rule at fsHz when it gives every one of them bit for bit
    // (the first stamp times fsHz, rounded, is the first index), freeing their storage;
    // true when the axis is uniform afterwards.
    bool compact(double fsHz);

    Eigen::Index size() const { return uniform_ ? count_ : stored_.size(); }
    double operator()(Eigen::Index k) const { return uniform_ ? rule_(k) : stored_[k]; }
    double operator[](Eigen::Index k) const { return (*this)(k); }
    bool isUniform() const { return uniform_; }
    AxisRef ref() const { return uniform_ ? rule_ : AxisRef(stored_.data()); }

    // Stamps first .. first + count - 1 (a uniform axis stays uniform).
    TimeAxis segment(Eigen::Index first, Eigen::Index count) const;
    // The stamps as a vector (a copy of a stored axis, the rule evaluated for a uniform one).
    Eigen::VectorXd values() const;
    // The same, moving a stored axis's stamps out (no copy).
    Eigen::VectorXd intoValues() &&;
    // The stored stamps, or the rule evaluated into scratch: no copy of a stored axis.
    const Eigen::VectorXd& valuesIn(Eigen::VectorXd& scratch) const;
    // True when the stamps never decrease (a uniform axis always).
    bool isNonDecreasing() const;
    // The largest |t| (NaN when a stamp is NaN); 0 for an empty axis.
    double maxAbsS() const;
    bool allFinite() const;
    // The same stamps, bit for bit, however each axis keeps them.
    bool operator==(const TimeAxis& other) const;

private:
    Eigen::VectorXd stored_;
    bool uniform_ = false;
    Eigen::Index count_ = 0; // of a uniform axis
    AxisRef rule_;           // of a uniform axis: no stored values
};

} // namespace vgyro
