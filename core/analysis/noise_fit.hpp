#pragma once
// Gyro noise terms read off an Allan deviation curve (IEEE Std 952 conventions): angle random
// walk from the -1/2 slope line at tau = 1 s, rate random walk from the +1/2 slope line at
// tau = 3 s, bias instability from the flat minimum; and the ARW correlation of an array.

#include "core/analysis/allan.hpp"
#include "core/model/recording.hpp"

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <string>

namespace vgyro {

// Cluster times minTauS <= tau <= maxTauS [s].
struct TauBounds {
    double minTauS = 0.0;
    double maxTauS = 0.0;
};

// The curve points a term was fitted on.
struct TauRegion {
    double minTauS = 0.0;
    double maxTauS = 0.0;
    std::size_t pointCount = 0;
};

struct ArwFit {
    double arwDpsPerSqrtHz = 0.0; // N = sigma(1 s) of the -1/2 line
    double arwDegPerSqrtHour = 0.0;
    TauRegion region;
};

struct RrwFit {
    double rrwDpsPerSqrtS = 0.0; // K = sigma(3 s) of the +1/2 line
    double rrwDegPerHourPerSqrtHour = 0.0;
    TauRegion region;
    // 1-sigma relative uncertainty of K from the equivalent degrees of freedom of the
    // region's points: ln ADEV has variance 1 / (2 edf); the points share their data, so
    // their errors are taken as fully correlated (the mean of 1 / sqrt(2 edf)). nullopt when
    // the curve carries no EDF.
    std::optional<double> relativeUncertainty;
};

struct BiasInstabilityFit {
    double biasInstabilityDps = 0.0; // min ADEV / 0.664
    double biasInstabilityDegPerHour = 0.0;
    double tauAtMinimumS = 0.0;
    // No flat region around the minimum wider than the ARW and RRW lines' own crossing: the
    // flicker floor lies below it, so the figure is only an upper bound.
    bool upperBound = false;
};

// A term is nullopt when the curve has no region for it.
struct NoiseFit {
    std::optional<ArwFit> arw;
    std::optional<RrwFit> rrw;
    std::optional<BiasInstabilityFit> biasInstability;
    // Without an RRW fit: why, e.g. "record too short for RRW: need about 5.2 h", or that
    // the record is long enough but its long-tau points scatter off the +1/2 slope.
    std::string rrwMissingReason;
    // The record length the RRW fit would need [s], when the record is too short for it and
    // the ARW line and the curve's last point (ADEV^2 = N^2 / tau + K^2 tau / 3) tell.
    std::optional<double> rrwRecordNeededS;
};

// Fewest curve points an RRW line is fitted on.
inline constexpr std::size_t kMinRrwPoints = 3;

struct NoiseFitOptions {
    // A point belongs to the -1/2 (+1/2) region when its local log-log slope is within this
    // distance of -1/2 (+1/2); the region is the longest run of such points (at least 2).
    double slopeTolerance = 0.15;
    // Fixed regions instead of the automatic search (at least 1 point must fall inside).
    std::optional<TauBounds> arwRegion;
    std::optional<TauBounds> rrwRegion;
    // The record's sample count, when known: the RRW uncertainty then uses the random-walk-FM
    // EDF of each point's cluster size (SP 1065; the noise that dominates the +1/2 region),
    // else the curve's own edf (computed for the noise its bounds assume).
    long long sampleCount = 0;
};

// Local slope d log(adev) / d log(tau) at every point: central differences inside, one-sided
// at the two ends. Throws std::invalid_argument for fewer than 2 points, sizes that differ,
// or a tau or ADEV that is not > 0 and finite (a log-log slope needs positive values).
std::vector<double> logLogSlopes(const AllanCurve& curve);

// Throws std::invalid_argument as logLogSlopes, for a tolerance not in (0, 0.5), for a
// fixed region whose bounds are invalid or hold no point of the curve, and for a fixed RRW
// region of fewer than kMinRrwPoints points.
NoiseFit fitNoise(const AllanCurve& curve, const NoiseFitOptions& options = {});

// Correlation matrix of the gyros' white rate noise, from the first differences of the
// rates: differencing keeps the correlation of white noise and removes the slow bias drift
// (the random-walk increments left over are tiny next to the white noise on a static
// record). Streamed in blocks of differences (memory O(N^2) beside the rates, not N x K).
// Throws std::invalid_argument when the recording is invalid, a channel's
// differences are all zero, or the estimate is not a valid (positive definite) correlation
// matrix.
Eigen::MatrixXd arwCorrelation(const Recording& recording);

} // namespace vgyro
