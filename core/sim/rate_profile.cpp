#include "core/sim/rate_profile.hpp"

#include "core/model/units.hpp"
#include "core/sim/normal_generator.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace vgyro {
namespace {

void requireFinite(double value, const char* what) {
    if (!std::isfinite(value)) {
        throw std::invalid_argument(std::string("rate profile: ") + what + " must be finite");
    }
}

void requirePositive(double value, const char* what) {
    if (!(value > 0.0) || !std::isfinite(value)) {
        throw std::invalid_argument(std::string("rate profile: ") + what +
                                    " must be finite and > 0");
    }
}

void validate(const rate::Constant& p) {
    requireFinite(p.rateDps, "constant rate");
}

void validate(const rate::Sine& p) {
    requireFinite(p.amplitudeDps, "sine amplitude");
    requirePositive(p.frequencyHz, "sine frequency");
    requireFinite(p.phaseRad, "sine phase");
    requireFinite(p.offsetDps, "sine offset");
}

void validate(const rate::Swing& p) {
    requireFinite(p.angleAmplitudeDeg, "swing angle amplitude");
    requirePositive(p.frequencyHz, "swing frequency");
}

void validate(const rate::Step& p) {
    requireFinite(p.rateBeforeDps, "rate before the step");
    requireFinite(p.rateAfterDps, "rate after the step");
    requireFinite(p.stepTimeS, "step time");
}

void validate(const rate::Ramp& p) {
    requireFinite(p.startRateDps, "ramp start rate");
    requireFinite(p.slopeDpsPerS, "ramp slope");
    requireFinite(p.startTimeS, "ramp start time");
}

void validate(const rate::Chirp& p) {
    requireFinite(p.amplitudeDps, "chirp amplitude");
    requirePositive(p.startFrequencyHz, "chirp start frequency");
    requirePositive(p.endFrequencyHz, "chirp end frequency");
    requirePositive(p.sweepDurationS, "chirp sweep duration");
}

// Times of a table or a segment list: as many as the values, finite, strictly increasing.
void validateTimes(const std::vector<double>& timesS, std::size_t valueCount, const char* what,
                   const char* values) {
    if (timesS.empty()) {
        throw std::invalid_argument(std::string("rate profile ") + what +
                                    " needs at least 1 point");
    }
    if (timesS.size() != valueCount) {
        throw std::invalid_argument(std::string("rate profile ") + what + " has " +
                                    std::to_string(timesS.size()) + " times but " +
                                    std::to_string(valueCount) + " " + values);
    }
    for (std::size_t i = 0; i < timesS.size(); ++i) {
        if (!std::isfinite(timesS[i])) {
            throw std::invalid_argument(std::string("rate profile ") + what + ": time " +
                                        std::to_string(i + 1) + " is not finite");
        }
        if (i > 0 && !(timesS[i] > timesS[i - 1])) {
            throw std::invalid_argument(std::string("rate profile ") + what +
                                        ": times must be strictly increasing (point " +
                                        std::to_string(i + 1) + ")");
        }
    }
}

void validate(const rate::RandomWalk& p) {
    requirePositive(p.qOmegaDegH, "random walk q_omega");
    requirePositive(p.stepS, "random walk step");
    requireFinite(p.startRateDps, "random walk start rate");
}

void validate(const rate::Table& p) {
    validateTimes(p.timesS, p.ratesDps.size(), "table", "rates");
    for (std::size_t i = 0; i < p.ratesDps.size(); ++i) {
        if (!std::isfinite(p.ratesDps[i])) {
            throw std::invalid_argument("rate profile table: point " + std::to_string(i + 1) +
                                        " is not finite");
        }
    }
}

// Each piece was validated when it was built.
void validate(const rate::Segments& p) {
    validateTimes(p.startTimesS, p.pieces.size(), "segment list", "pieces");
}

double rateAt(const rate::Constant& p, double) {
    return p.rateDps;
}

double rateAt(const rate::Sine& p, double timeS) {
    return p.offsetDps +
           p.amplitudeDps * std::sin(units::kRadPerCycle * p.frequencyHz * timeS + p.phaseRad);
}

double rateAt(const rate::Swing& p, double timeS) {
    return p.rateAmplitudeDps() * std::sin(units::kRadPerCycle * p.frequencyHz * timeS);
}

double rateAt(const rate::Step& p, double timeS) {
    return timeS < p.stepTimeS ? p.rateBeforeDps : p.rateAfterDps;
}

double rateAt(const rate::Ramp& p, double timeS) {
    return timeS < p.startTimeS ? p.startRateDps
                                : p.startRateDps + p.slopeDpsPerS * (timeS - p.startTimeS);
}

double rateAt(const rate::Chirp& p, double timeS) {
    const double f0 = p.startFrequencyHz;
    const double f1 = p.endFrequencyHz;
    const double d = p.sweepDurationS;
    double cycles = 0.0;
    if (timeS <= 0.0) {
        cycles = f0 * timeS;
    } else if (timeS <= d) {
        cycles = f0 * timeS + (f1 - f0) * timeS * timeS / (2.0 * d);
    } else {
        cycles = (f0 + f1) * d / 2.0 + f1 * (timeS - d);
    }
    return p.amplitudeDps * std::sin(units::kRadPerCycle * cycles);
}

double rateAt(const rate::Table& p, double timeS) {
    if (timeS <= p.timesS.front()) {
        return p.ratesDps.front();
    }
    if (timeS >= p.timesS.back()) {
        return p.ratesDps.back();
    }
    const auto upper = std::upper_bound(p.timesS.begin(), p.timesS.end(), timeS);
    const auto i = static_cast<std::size_t>(upper - p.timesS.begin());
    const double fraction = (timeS - p.timesS[i - 1]) / (p.timesS[i] - p.timesS[i - 1]);
    return p.ratesDps[i - 1] + fraction * (p.ratesDps[i] - p.ratesDps[i - 1]);
}

double rateAt(const rate::RandomWalk&, double) {
    // Evaluated through the profile's RandomWalkPath, which holds the drawn values.
    throw std::logic_error("random walk evaluated without its path");
}

double rateAt(const rate::Segments& p, double timeS) {
    const auto upper = std::upper_bound(p.startTimesS.begin(), p.startTimesS.end(), timeS);
    const auto i = upper == p.startTimesS.begin()
                       ? std::size_t{0}
                       : static_cast<std::size_t>(upper - p.startTimesS.begin()) - 1;
    return p.pieces[i].rateDps(timeS - p.startTimesS[i]);
}

void describeTo(std::ostream& out, const rate::Constant& p) {
    out << "constant " << p.rateDps << " deg/s";
}

void describeTo(std::ostream& out, const rate::Sine& p) {
    out << "sine " << p.amplitudeDps << " deg/s, " << p.frequencyHz << " Hz";
    if (p.phaseRad != 0.0) {
        out << ", phase " << p.phaseRad << " rad";
    }
    if (p.offsetDps != 0.0) {
        out << ", offset " << p.offsetDps << " deg/s";
    }
}

void describeTo(std::ostream& out, const rate::Swing& p) {
    out << "swing " << p.angleAmplitudeDeg << " deg at " << p.frequencyHz << " Hz (rate amplitude "
        << p.rateAmplitudeDps() << " deg/s)";
}

void describeTo(std::ostream& out, const rate::Step& p) {
    out << "step " << p.rateBeforeDps << " -> " << p.rateAfterDps << " deg/s at " << p.stepTimeS
        << " s";
}

void describeTo(std::ostream& out, const rate::Ramp& p) {
    out << "ramp from " << p.startRateDps << " deg/s at " << p.startTimeS << " s, slope "
        << p.slopeDpsPerS << " deg/s^2";
}

void describeTo(std::ostream& out, const rate::Chirp& p) {
    out << "chirp " << p.amplitudeDps << " deg/s, " << p.startFrequencyHz << " -> "
        << p.endFrequencyHz << " Hz over " << p.sweepDurationS << " s";
}

void describeTo(std::ostream& out, const rate::Table& p) {
    out << "table of " << p.timesS.size() << " points, " << p.timesS.front() << " .. "
        << p.timesS.back() << " s";
}

void describeTo(std::ostream& out, const rate::RandomWalk& p) {
    out << "random walk q_omega " << p.qOmegaDegH << " deg/h (sigma_omega " << p.qOmegaDegH / 3600.0
        << " (deg/s)/sqrt(s)), step " << p.stepS << " s, seed " << p.seed << ", from "
        << p.startRateDps << " deg/s";
}

void describeTo(std::ostream& out, const rate::Segments& p) {
    out << "segments:";
    for (std::size_t i = 0; i < p.pieces.size(); ++i) {
        out << (i == 0 ? " " : "; ") << p.pieces[i].describe() << " from " << p.startTimesS[i]
            << " s";
    }
}

} // namespace

namespace detail {

// The walk's values at k dt, drawn on demand in order (so any evaluation order gives the
// same walk); the mutex lets copies of one profile be evaluated from several threads.
class RandomWalkPath {
public:
    explicit RandomWalkPath(const rate::RandomWalk& walk)
        : stepS_(walk.stepS)
        , incrementStdDps_(walk.qOmegaDegH / 3600.0 * std::sqrt(walk.stepS))
        , normal_(walk.seed)
        , valuesDps_{walk.startRateDps} {}

    double at(double timeS) {
        if (!(timeS > 0.0)) {
            return valuesDps_.front();
        }
        const double steps = timeS / stepS_;
        const double nearest = std::round(steps);
        // A sample time k / fs with dt = 1 / fs lands on step k up to rounding.
        const bool onStep = std::abs(steps - nearest) <= 1e-9 * std::max(1.0, nearest);
        const double below = onStep ? nearest : std::floor(steps);
        const auto k = static_cast<std::size_t>(below);
        const std::lock_guard<std::mutex> lock(mutex_);
        while (valuesDps_.size() < k + 2) {
            valuesDps_.push_back(valuesDps_.back() + incrementStdDps_ * normal_.next());
        }
        if (onStep) {
            return valuesDps_[k];
        }
        const double fraction = steps - below;
        return valuesDps_[k] + fraction * (valuesDps_[k + 1] - valuesDps_[k]);
    }

private:
    double stepS_;
    double incrementStdDps_;
    NormalGenerator normal_;
    std::vector<double> valuesDps_;
    std::mutex mutex_;
};

} // namespace detail

double rate::Swing::rateAmplitudeDps() const {
    return angleAmplitudeDeg * units::kRadPerCycle * frequencyHz;
}

RateProfile::RateProfile(Kind kind)
    : kind_(std::move(kind)) {
    std::visit([](const auto& p) { validate(p); }, kind_);
    if (const auto* walk = std::get_if<rate::RandomWalk>(&kind_)) {
        walk_ = std::make_shared<detail::RandomWalkPath>(*walk);
    }
}

RateProfile RateProfile::constant(double rateDps) {
    return RateProfile(rate::Constant{rateDps});
}

RateProfile RateProfile::sine(double amplitudeDps, double frequencyHz, double phaseRad,
                              double offsetDps) {
    return RateProfile(rate::Sine{amplitudeDps, frequencyHz, phaseRad, offsetDps});
}

RateProfile RateProfile::swingFromAngle(double angleAmplitudeDeg, double frequencyHz) {
    return RateProfile(rate::Swing{angleAmplitudeDeg, frequencyHz});
}

RateProfile RateProfile::swingFromRate(double rateAmplitudeDps, double frequencyHz) {
    // Checked before it becomes a divisor.
    requirePositive(frequencyHz, "swing frequency");
    return swingFromAngle(rateAmplitudeDps / (units::kRadPerCycle * frequencyHz), frequencyHz);
}

RateProfile RateProfile::step(double rateBeforeDps, double rateAfterDps, double stepTimeS) {
    return RateProfile(rate::Step{rateBeforeDps, rateAfterDps, stepTimeS});
}

RateProfile RateProfile::ramp(double startRateDps, double slopeDpsPerS, double startTimeS) {
    return RateProfile(rate::Ramp{startRateDps, slopeDpsPerS, startTimeS});
}

RateProfile RateProfile::chirp(double amplitudeDps, double startFrequencyHz, double endFrequencyHz,
                               double sweepDurationS) {
    return RateProfile(rate::Chirp{amplitudeDps, startFrequencyHz, endFrequencyHz, sweepDurationS});
}

RateProfile RateProfile::table(std::vector<double> timesS, std::vector<double> ratesDps) {
    return RateProfile(rate::Table{std::move(timesS), std::move(ratesDps)});
}

RateProfile RateProfile::randomWalk(double qOmegaDegH, double stepS, std::uint64_t seed,
                                    double startRateDps) {
    return RateProfile(rate::RandomWalk{qOmegaDegH, stepS, seed, startRateDps});
}

RateProfile RateProfile::segments(std::vector<double> startTimesS,
                                  std::vector<RateProfile> pieces) {
    return RateProfile(rate::Segments{std::move(startTimesS), std::move(pieces)});
}

double RateProfile::rateDps(double timeS) const {
    if (walk_) {
        return walk_->at(timeS);
    }
    return std::visit([timeS](const auto& p) { return rateAt(p, timeS); }, kind_);
}

std::string RateProfile::describe() const {
    std::ostringstream out;
    std::visit([&out](const auto& p) { describeTo(out, p); }, kind_);
    return out.str();
}

} // namespace vgyro
