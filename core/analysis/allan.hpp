#pragma once
// Allan deviation of rate data (IEEE Std 952, NIST SP 1065; the conventions of AllanTools'
// oadev/adev with data_type="freq"), with chi-square confidence bounds. Rates in deg/s,
// cluster times in s.

#include "core/model/recording.hpp"

#include <Eigen/Core>
#include <string>
#include <vector>

namespace vgyro {

// One Allan deviation curve; all vectors have one entry per cluster size.
struct AllanCurve {
    std::vector<double> tauS;           // m / fs
    std::vector<double> adevDps;        // Allan deviation [deg/s]
    std::vector<double> lowerDps;       // 1-sigma (68.3 %) lower bound [deg/s]
    std::vector<double> upperDps;       // 1-sigma (68.3 %) upper bound [deg/s]
    std::vector<long long> clusterSize; // m, in samples
    std::vector<double> edf;            // equivalent degrees of freedom of each estimate
};

// The noise the confidence bounds assume (NIST SP 1065 Table 5 "simple" EDF formulas).
enum class AllanConfidenceNoise {
    WhiteFm,      // white rate noise (angle random walk), the usual choice
    RandomWalkFm, // rate random walk
};

struct AllanOptions {
    // Log-spaced cluster sizes: round(10^(i / pointsPerDecade)), duplicates dropped.
    int pointsPerDecade = 10;
    // Explicit cluster sizes m [samples]; when given, pointsPerDecade is not used.
    std::vector<long long> clusterSizes;
    // Explicit cluster times [s], each converted to m = round(tau fs); exclusive with
    // clusterSizes.
    std::vector<double> tausS;
    AllanConfidenceNoise confidenceNoise = AllanConfidenceNoise::WhiteFm;
};

// Largest cluster size for n rate samples: floor((n - 1) / 2), so that the overlapping
// estimate has at least 2 terms and the non-overlapping one at least 2 clusters.
long long maxClusterSize(long long sampleCount);

// The cluster sizes the options ask for, ascending and unique. Throws std::invalid_argument
// when n < 3, pointsPerDecade < 1, both explicit lists are given, or an explicit m (or tau)
// falls outside 1 .. maxClusterSize(n) (or is not finite).
std::vector<long long> allanClusterSizes(long long sampleCount, double fsHz,
                                         const AllanOptions& options);

// Overlapping Allan deviation, computed from the angle series theta (prefix sum of the
// rates times T, n + 1 points from 0):
//   AVAR(m T) = sum_{k=0}^{n-2m} (theta_{k+2m} - 2 theta_{k+m} + theta_k)^2
//               / (2 (m T)^2 (n + 1 - 2m)),
// in O(n) per cluster size. Throws std::invalid_argument when fs is not > 0 and finite,
// a rate is not finite, the record is too short (n < 3), the options are invalid, or the
// rate is constant (its Allan deviation is identically 0, which has no log-log slope).
AllanCurve overlappingAllanDeviation(const Eigen::Ref<const Eigen::VectorXd>& rateDps, double fsHz,
                                     const AllanOptions& options = {});

// Non-overlapping Allan deviation from the M = floor(n / m) cluster means ybar_j:
//   AVAR(m T) = sum_{j=0}^{M-2} (ybar_{j+1} - ybar_j)^2 / (2 (M - 1)),
// with edf = M - 1 (one degree of freedom per difference). Throws as the overlapping one.
AllanCurve nonOverlappingAllanDeviation(const Eigen::Ref<const Eigen::VectorXd>& rateDps,
                                        double fsHz, const AllanOptions& options = {});

// Equivalent degrees of freedom of an overlapping AVAR estimate with cluster size m from
// n rate samples (SP 1065 Table 5, with its N = n + 1 phase points). Throws
// std::invalid_argument unless 1 <= m <= maxClusterSize(n).
double overlappingAllanEdf(long long sampleCount, long long clusterSize,
                           AllanConfidenceNoise noise);

// The p-quantile of the chi-square distribution with dof > 0 degrees of freedom, found by
// bisection on the regularized lower incomplete gamma function P(dof/2, x/2) (series below
// its mean, continued fraction above) to about 1e-12 relative. Throws std::invalid_argument
// unless 0 < p < 1 and dof > 0 is finite.
double chiSquareQuantile(double p, double dof);

// One labelled curve of a recording.
struct ChannelAllanCurve {
    std::string label;
    AllanCurve curve;
};

// The overlapping Allan deviation of every gyro (labelled by channel name, "gyro i" when the
// recording has none), then of the plain mean of the gyros (kMeanOfGyrosLabel). Throws when
// the recording is invalid and as overlappingAllanDeviation.
std::vector<ChannelAllanCurve> recordingAllanCurves(const Recording& recording,
                                                    const AllanOptions& options = {});

} // namespace vgyro
