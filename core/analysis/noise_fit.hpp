#pragma once
// Gyro noise terms read off an Allan deviation curve (IEEE Std 952 conventions): angle random
// walk from the -1/2 slope line at tau = 1 s, rate random walk from the +1/2 slope line at
// tau = 3 s, bias instability from the flat minimum; and the ARW correlation of an array.

#include "core/analysis/allan.hpp"
#include "core/model/recording.hpp"

#include <Eigen/Core>
#include <cstddef>
#include <optional>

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
};

struct BiasInstabilityFit {
    double biasInstabilityDps = 0.0; // min ADEV / 0.664
    double biasInstabilityDegPerHour = 0.0;
    double tauAtMinimumS = 0.0;
};

// A term is nullopt when the curve has no region for it.
struct NoiseFit {
    std::optional<ArwFit> arw;
    std::optional<RrwFit> rrw;
    std::optional<BiasInstabilityFit> biasInstability;
};

struct NoiseFitOptions {
    // A point belongs to the -1/2 (+1/2) region when its local log-log slope is within this
    // distance of -1/2 (+1/2); the region is the longest run of such points (at least 2).
    double slopeTolerance = 0.15;
    // Fixed regions instead of the automatic search (at least 1 point must fall inside).
    std::optional<TauBounds> arwRegion;
    std::optional<TauBounds> rrwRegion;
};

// Local slope d log(adev) / d log(tau) at every point: central differences inside, one-sided
// at the two ends. Throws std::invalid_argument for fewer than 2 points, sizes that differ,
// or a tau or ADEV that is not > 0 and finite (a log-log slope needs positive values).
std::vector<double> logLogSlopes(const AllanCurve& curve);

// Throws std::invalid_argument as logLogSlopes, for a tolerance not in (0, 0.5), and for a
// fixed region whose bounds are invalid or hold no point of the curve.
NoiseFit fitNoise(const AllanCurve& curve, const NoiseFitOptions& options = {});

// Correlation matrix of the gyros' white rate noise, from the first differences of the
// rates: differencing keeps the correlation of white noise and removes the slow bias drift
// (the random-walk increments left over are tiny next to the white noise on a static
// record). Throws std::invalid_argument when the recording is invalid, a channel's
// differences are all zero, or the estimate is not a valid (positive definite) correlation
// matrix.
Eigen::MatrixXd arwCorrelation(const Recording& recording);

} // namespace vgyro
