#include "analysis/allan.hpp"

#include "analysis/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace vgyro {
namespace {

// Probability in each tail outside +-1 sigma of a normal distribution.
constexpr double kOneSigmaTail = 0.5 * (1.0 - 0.6826894921370859);
// Terms summed in double before the partial sum joins the long double total: short enough
// that the double rounding stays near 1e-13 relative, long enough for Eigen's vector loop.
constexpr Eigen::Index kChunkTerms = Eigen::Index{1} << 14;

void requireRates(const Eigen::Ref<const Eigen::VectorXd>& rateDps, double fsHz) {
    if (!(fsHz > 0.0) || !std::isfinite(fsHz)) {
        throw std::invalid_argument("Allan deviation: the sample rate must be > 0 Hz and finite");
    }
    if (rateDps.size() < 3) {
        throw std::invalid_argument(
            "recording too short for an Allan deviation (need at least 3 samples, got " +
            std::to_string(rateDps.size()) + ")");
    }
    if (!rateDps.allFinite()) {
        throw std::invalid_argument("Allan deviation: the rates contain NaN or infinite values");
    }
    if (rateDps.maxCoeff() == rateDps.minCoeff()) {
        std::ostringstream msg;
        msg << "Allan deviation: the rate is constant (" << rateDps(0)
            << " deg/s in every sample), so its Allan deviation is identically 0 and no noise "
               "can be identified";
        throw std::invalid_argument(msg.str());
    }
}

std::string clusterRangeText(long long maxM, double fsHz) {
    std::ostringstream text;
    text << "1 .. " << maxM << " samples (tau " << 1.0 / fsHz << " .. "
         << static_cast<double>(maxM) / fsHz << " s)";
    return text.str();
}

std::vector<long long> logSpacedClusterSizes(long long maxM, int pointsPerDecade) {
    std::vector<long long> sizes;
    for (int i = 0;; ++i) {
        const auto m = std::llround(std::pow(10.0, i / static_cast<double>(pointsPerDecade)));
        if (m > maxM) {
            return sizes;
        }
        if (sizes.empty() || sizes.back() != m) {
            sizes.push_back(m);
        }
    }
}

std::vector<long long> clusterSizesOfTaus(const std::vector<double>& tausS, double fsHz,
                                          long long maxM) {
    std::vector<long long> sizes;
    for (const double tauS : tausS) {
        const double m = std::round(tauS * fsHz);
        if (!std::isfinite(tauS) || m < 1.0 || m > static_cast<double>(maxM)) {
            std::ostringstream msg;
            msg << "Allan deviation: tau = " << tauS << " s is outside the valid cluster sizes "
                << clusterRangeText(maxM, fsHz);
            throw std::invalid_argument(msg.str());
        }
        sizes.push_back(static_cast<long long>(m));
    }
    return sizes;
}

void requireClusterSizesInRange(const std::vector<long long>& sizes, long long maxM, double fsHz) {
    for (const long long m : sizes) {
        if (m < 1 || m > maxM) {
            throw std::invalid_argument("Allan deviation: cluster size " + std::to_string(m) +
                                        " is outside the valid range " +
                                        clusterRangeText(maxM, fsHz));
        }
    }
}

// theta_k = T sum_{j<k} (y_j - mean y), k = 0..n. Removing the mean changes theta by a ramp,
// which second differences cancel, and keeps theta (hence the rounding of its differences)
// small; the running sum is long double so that long records do not drift.
Eigen::VectorXd angleSeriesDeg(const Eigen::Ref<const Eigen::VectorXd>& rateDps, double fsHz) {
    const double meanDps = rateDps.mean();
    const long double samplePeriodS = 1.0L / static_cast<long double>(fsHz);
    Eigen::VectorXd thetaDeg = Eigen::VectorXd::Zero(rateDps.size() + 1);
    long double sumDps = 0.0L;
    for (Eigen::Index k = 0; k < rateDps.size(); ++k) {
        sumDps += static_cast<long double>(rateDps(k) - meanDps);
        thetaDeg(k + 1) = static_cast<double>(sumDps * samplePeriodS);
    }
    return thetaDeg;
}

// sum_{j<count} (theta_{sj+2m} - 2 theta_{sj+m} + theta_{sj})^2 for one chunk, s the stride
// of Span (1 when Span has no stride argument).
template <typename Span, typename... Stride>
double chunkSquaredSecondDifferences(const double* thetaDeg, Eigen::Index m, Eigen::Index count,
                                     Stride... stride) {
    const Span later(thetaDeg + 2 * m, count, stride...);
    const Span middle(thetaDeg + m, count, stride...);
    const Span first(thetaDeg, count, stride...);
    return (later - 2.0 * middle + first).squaredNorm();
}

// Second differences summed for cluster size m: every overlapping one, or one per pair of
// adjacent disjoint clusters.
Eigen::Index termCount(Eigen::Index n, Eigen::Index m, bool overlapping) {
    return overlapping ? n + 1 - 2 * m : n / m - 1;
}

// The sums of squared second differences for every cluster size (ascending). The chunk loop
// is outside the cluster-size loop so that a chunk of theta (and, for small m, its whole
// stencil) is read from cache once for all sizes instead of from memory once per size.
std::vector<long double> secondDifferenceSums(const Eigen::VectorXd& thetaDeg,
                                              const std::vector<long long>& sizes,
                                              bool overlapping) {
    const Eigen::Index n = thetaDeg.size() - 1;
    std::vector<long double> sums(sizes.size(), 0.0L);
    const Eigen::Index mostTerms =
        termCount(n, static_cast<Eigen::Index>(sizes.front()), overlapping);
    for (Eigen::Index done = 0; done < mostTerms; done += kChunkTerms) {
        for (std::size_t i = 0; i < sizes.size(); ++i) {
            const auto m = static_cast<Eigen::Index>(sizes[i]);
            const Eigen::Index count = termCount(n, m, overlapping);
            if (done >= count) {
                break; // larger sizes have fewer terms still
            }
            const Eigen::Index terms = std::min(kChunkTerms, count - done);
            const double part =
                overlapping ? chunkSquaredSecondDifferences<Eigen::Map<const Eigen::VectorXd>>(
                                  thetaDeg.data() + done, m, terms)
                            : chunkSquaredSecondDifferences<
                                  Eigen::Map<const Eigen::VectorXd, 0, Eigen::InnerStride<>>>(
                                  thetaDeg.data() + done * m, m, terms, Eigen::InnerStride<>(m));
            sums[i] += static_cast<long double>(part);
        }
    }
    return sums;
}

void appendPoint(AllanCurve& curve, long long m, double fsHz, double avarDps2, double edf) {
    const double adevDps = std::sqrt(avarDps2);
    curve.clusterSize.push_back(m);
    curve.tauS.push_back(static_cast<double>(m) / fsHz);
    curve.adevDps.push_back(adevDps);
    curve.edf.push_back(edf);
    // AVAR * edf / chi2(edf) ~ the true AVAR; the upper chi2 quantile gives the lower bound.
    curve.lowerDps.push_back(adevDps *
                             std::sqrt(edf / chiSquareQuantile(1.0 - kOneSigmaTail, edf)));
    curve.upperDps.push_back(adevDps * std::sqrt(edf / chiSquareQuantile(kOneSigmaTail, edf)));
}

// Regularized lower incomplete gamma P(a, x) for a > 0, x >= 0 (Numerical Recipes 6.2).
double regularizedLowerGamma(double a, double x) {
    if (x <= 0.0) {
        return 0.0;
    }
    constexpr double kEpsilon = 1e-15;
    constexpr int kMaxTerms = 100000;
    const double logPrefactor = -x + a * std::log(x) - std::lgamma(a);
    if (x < a + 1.0) {
        // Series: P = e^-x x^a / Gamma(a) * sum_k x^k / (a (a+1) ... (a+k)).
        double term = 1.0 / a;
        double sum = term;
        for (int k = 1; k < kMaxTerms && std::abs(term) > kEpsilon * std::abs(sum); ++k) {
            term *= x / (a + k);
            sum += term;
        }
        return sum * std::exp(logPrefactor);
    }
    // Continued fraction for Q = 1 - P, modified Lentz.
    constexpr double kTiny = 1e-300;
    double b = x + 1.0 - a;
    double c = 1.0 / kTiny;
    double d = 1.0 / b;
    double h = d;
    for (int i = 1; i < kMaxTerms; ++i) {
        const double an = -i * (i - a);
        b += 2.0;
        d = an * d + b;
        d = std::abs(d) < kTiny ? kTiny : d;
        c = b + an / c;
        c = std::abs(c) < kTiny ? kTiny : c;
        d = 1.0 / d;
        const double delta = d * c;
        h *= delta;
        if (std::abs(delta - 1.0) < kEpsilon) {
            break;
        }
    }
    return 1.0 - std::exp(logPrefactor) * h;
}

AllanCurve allanDeviation(const Eigen::Ref<const Eigen::VectorXd>& rateDps, double fsHz,
                          const AllanOptions& options, bool overlapping) {
    requireRates(rateDps, fsHz);
    const Eigen::Index n = rateDps.size();
    const std::vector<long long> sizes = allanClusterSizes(n, fsHz, options);
    const Eigen::VectorXd thetaDeg = angleSeriesDeg(rateDps, fsHz);
    const std::vector<long double> sums = secondDifferenceSums(thetaDeg, sizes, overlapping);
    AllanCurve curve;
    for (std::size_t i = 0; i < sizes.size(); ++i) {
        const long long clusterSize = sizes[i];
        const auto m = static_cast<Eigen::Index>(clusterSize);
        const double tauS = static_cast<double>(m) / fsHz;
        const Eigen::Index terms = termCount(n, m, overlapping);
        const double avarDps2 =
            static_cast<double>(sums[i] / (2.0L * static_cast<long double>(tauS * tauS) *
                                           static_cast<long double>(terms)));
        const double edf = overlapping
                               ? overlappingAllanEdf(n, clusterSize, options.confidenceNoise)
                               : static_cast<double>(terms);
        appendPoint(curve, clusterSize, fsHz, avarDps2, edf);
    }
    return curve;
}

std::string channelLabel(const Recording& recording, int channel) {
    return recording.channelNames.empty()
               ? "gyro " + std::to_string(channel + 1)
               : recording.channelNames[static_cast<std::size_t>(channel)];
}

} // namespace

long long maxClusterSize(long long sampleCount) {
    return sampleCount < 1 ? 0 : (sampleCount - 1) / 2;
}

std::vector<long long> allanClusterSizes(long long sampleCount, double fsHz,
                                         const AllanOptions& options) {
    if (sampleCount < 3) {
        throw std::invalid_argument(
            "recording too short for an Allan deviation (need at least 3 samples, got " +
            std::to_string(sampleCount) + ")");
    }
    if (!options.clusterSizes.empty() && !options.tausS.empty()) {
        throw std::invalid_argument(
            "Allan deviation: give explicit cluster sizes or explicit taus, not both");
    }
    if (options.pointsPerDecade < 1) {
        throw std::invalid_argument("Allan deviation: points per decade must be >= 1, got " +
                                    std::to_string(options.pointsPerDecade));
    }
    const long long maxM = maxClusterSize(sampleCount);
    std::vector<long long> sizes = options.clusterSizes;
    if (!options.tausS.empty()) {
        sizes = clusterSizesOfTaus(options.tausS, fsHz, maxM);
    } else if (sizes.empty()) {
        sizes = logSpacedClusterSizes(maxM, options.pointsPerDecade);
    }
    requireClusterSizesInRange(sizes, maxM, fsHz);
    std::sort(sizes.begin(), sizes.end());
    sizes.erase(std::unique(sizes.begin(), sizes.end()), sizes.end());
    return sizes;
}

AllanCurve overlappingAllanDeviation(const Eigen::Ref<const Eigen::VectorXd>& rateDps, double fsHz,
                                     const AllanOptions& options) {
    return allanDeviation(rateDps, fsHz, options, true);
}

AllanCurve nonOverlappingAllanDeviation(const Eigen::Ref<const Eigen::VectorXd>& rateDps,
                                        double fsHz, const AllanOptions& options) {
    return allanDeviation(rateDps, fsHz, options, false);
}

double overlappingAllanEdf(long long sampleCount, long long clusterSize,
                           AllanConfidenceNoise noise) {
    if (clusterSize < 1 || clusterSize > maxClusterSize(sampleCount)) {
        throw std::invalid_argument("Allan EDF: cluster size " + std::to_string(clusterSize) +
                                    " is outside 1 .. " +
                                    std::to_string(maxClusterSize(sampleCount)));
    }
    const auto phasePoints = static_cast<double>(sampleCount + 1); // SP 1065's N
    const auto m = static_cast<double>(clusterSize);
    if (noise == AllanConfidenceNoise::WhiteFm) {
        return (3.0 * (phasePoints - 1.0) / (2.0 * m) - 2.0 * (phasePoints - 2.0) / phasePoints) *
               4.0 * m * m / (4.0 * m * m + 5.0);
    }
    const double nm1 = phasePoints - 1.0;
    return (phasePoints - 2.0) / m * (nm1 * nm1 - 3.0 * m * nm1 + 4.0 * m * m) /
           ((phasePoints - 3.0) * (phasePoints - 3.0));
}

double chiSquareQuantile(double p, double dof) {
    if (!(p > 0.0 && p < 1.0)) {
        throw std::invalid_argument("chi-square quantile: p must lie in (0, 1)");
    }
    if (!(dof > 0.0) || !std::isfinite(dof)) {
        throw std::invalid_argument("chi-square quantile: degrees of freedom must be > 0");
    }
    const double a = 0.5 * dof;
    double low = 0.0;
    double high = dof + 10.0 * std::sqrt(2.0 * dof) + 10.0;
    while (regularizedLowerGamma(a, 0.5 * high) < p) {
        high *= 2.0;
    }
    for (int i = 0; i < 200 && high - low > 1e-13 * high; ++i) {
        const double mid = 0.5 * (low + high);
        (regularizedLowerGamma(a, 0.5 * mid) < p ? low : high) = mid;
    }
    return 0.5 * (low + high);
}

std::vector<ChannelAllanCurve> recordingAllanCurves(const Recording& recording,
                                                    const AllanOptions& options) {
    recording.validate();
    std::vector<ChannelAllanCurve> curves;
    for (int channel = 0; channel < recording.gyroCount(); ++channel) {
        curves.push_back({channelLabel(recording, channel),
                          overlappingAllanDeviation(recording.ratesDps.row(channel).transpose(),
                                                    recording.fsHz, options)});
    }
    curves.push_back({std::string(kMeanOfGyrosLabel),
                      overlappingAllanDeviation(recording.ratesDps.colwise().mean().transpose(),
                                                recording.fsHz, options)});
    return curves;
}

} // namespace vgyro
