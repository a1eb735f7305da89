#include "core/analysis/allan.hpp"

#include "core/analysis/statistics.hpp"
#include "core/model/huge_pages.hpp"
#include "core/widest_simd.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <future>
#include <limits>
#include <math.h> // lgamma_r
#include <sstream>
#include <stdexcept>
#include <thread>

namespace vgyro {
namespace {

// Probability in each tail outside +-1 sigma of a normal distribution.
constexpr double kOneSigmaTail = 0.5 * (1.0 - 0.6826894921370859);
// Terms summed in double before the partial sum joins the long double total: short enough
// that the double rounding stays near 1e-13 relative, long enough for the vector loop.
constexpr Eigen::Index kChunkTerms = Eigen::Index{1} << 14;
// Cluster sizes whose stencil (2m + 1 doubles) fits a 1 MiB L2 cache share one sweep over the
// angles, in chunks short enough that all their stencils' current rows stay in L1/L2.
constexpr Eigen::Index kSharedSweepMaxCluster = Eigen::Index{1} << 16;
constexpr Eigen::Index kSharedSweepChunk = 512;

void requireSampleRate(double fsHz) {
    if (!(fsHz > 0.0) || !std::isfinite(fsHz)) {
        throw std::invalid_argument("Allan deviation: the sample rate must be > 0 Hz and finite");
    }
}

void requireLength(Eigen::Index sampleCount) {
    if (sampleCount < 3) {
        throw std::invalid_argument(
            "recording too short for an Allan deviation (need at least 3 samples, got " +
            std::to_string(sampleCount) + ")");
    }
}

void requireNotConstant(double minDps, double maxDps) {
    if (maxDps == minDps) {
        std::ostringstream msg;
        msg << "Allan deviation: the rate is constant (" << minDps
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

// What the angle series of one channel needs to know first: its mean (to remove) and whether
// it is constant.
struct ChannelSpread {
    double sumDps = 0.0;
    double minDps = std::numeric_limits<double>::infinity();
    double maxDps = -std::numeric_limits<double>::infinity();
    Eigen::Index count = 0;

    void add(double rateDps) {
        sumDps += rateDps;
        minDps = std::min(minDps, rateDps);
        maxDps = std::max(maxDps, rateDps);
        ++count;
    }
    double meanDps() const { return sumDps / static_cast<double>(count); }
};

// The overlapping kernel below is compiled for the widest vectors the processor has
// (widest_simd.hpp).

// sum_{j<count} (theta_{j+2m} - 2 theta_{j+m} + theta_j)^2 in 16 independent partial sums,
// two vectors of 8 lanes (GCC vector types: one zmm register each with AVX-512, two ymm with
// AVX2, four xmm otherwise), so the rounding order is the same whatever the vector width.
VGYRO_WIDEST_SIMD double overlappingChunkSum(const double* thetaDeg, Eigen::Index m,
                                             Eigen::Index count) {
    using Lanes = double __attribute__((vector_size(8 * sizeof(double))));
    constexpr Eigen::Index kLanes = 8;
    // Loads through memcpy: theta + j is not aligned, and no vector crosses a function
    // boundary (that would change the ABI between the versions).
    const auto addSquares = [&](Lanes& sums, Eigen::Index j) {
        Lanes later;
        Lanes middle;
        Lanes first;
        std::memcpy(&later, thetaDeg + j + 2 * m, sizeof(Lanes));
        std::memcpy(&middle, thetaDeg + j + m, sizeof(Lanes));
        std::memcpy(&first, thetaDeg + j, sizeof(Lanes));
        const Lanes d = (later - 2.0 * middle) + first;
        sums += d * d;
    };
    Lanes low = {};
    Lanes high = {};
    Eigen::Index j = 0;
    for (; j + 2 * kLanes <= count; j += 2 * kLanes) {
        addSquares(low, j);
        addSquares(high, j + kLanes);
    }
    double sum = 0.0;
    for (Eigen::Index l = 0; l < kLanes; ++l) {
        sum += low[l];
    }
    for (Eigen::Index l = 0; l < kLanes; ++l) {
        sum += high[l];
    }
    for (; j < count; ++j) {
        const double d = (thetaDeg[j + 2 * m] - 2.0 * thetaDeg[j + m]) + thetaDeg[j];
        sum += d * d;
    }
    return sum;
}

// Second differences summed for cluster size m: every overlapping one, or one per pair of
// adjacent disjoint clusters.
Eigen::Index termCount(Eigen::Index n, Eigen::Index m, bool overlapping) {
    return overlapping ? n + 1 - 2 * m : n / m - 1;
}

// The overlapping sums for every cluster size (ascending). Each term reads theta at j, j + m
// and j + 2m, so the work is memory traffic: sizes up to kSharedSweepMaxCluster share one
// sweep over theta in short chunks (their stencils span at most 1 MiB, which stays in a
// core's L2 cache as the sweep passes, so theta comes from memory once for all of them);
// each larger size gets its own sweep, whose span stays in the last-level cache.
std::vector<long double> overlappingSums(const Eigen::Ref<const Eigen::VectorXd>& thetaDeg,
                                         const std::vector<long long>& sizes) {
    const Eigen::Index n = thetaDeg.size() - 1;
    std::vector<long double> sums(sizes.size(), 0.0L);
    std::size_t shared = 0;
    while (shared < sizes.size() && sizes[shared] <= kSharedSweepMaxCluster) {
        ++shared;
    }
    if (shared > 0) {
        const Eigen::Index mostTerms = termCount(n, static_cast<Eigen::Index>(sizes[0]), true);
        for (Eigen::Index done = 0; done < mostTerms; done += kSharedSweepChunk) {
            for (std::size_t i = 0; i < shared; ++i) {
                const auto m = static_cast<Eigen::Index>(sizes[i]);
                const Eigen::Index count = termCount(n, m, true);
                if (done >= count) {
                    break; // larger sizes have fewer terms still
                }
                sums[i] += static_cast<long double>(overlappingChunkSum(
                    thetaDeg.data() + done, m, std::min(kSharedSweepChunk, count - done)));
            }
        }
    }
    for (std::size_t i = shared; i < sizes.size(); ++i) {
        const auto m = static_cast<Eigen::Index>(sizes[i]);
        const Eigen::Index count = termCount(n, m, true);
        for (Eigen::Index done = 0; done < count; done += kChunkTerms) {
            sums[i] += static_cast<long double>(overlappingChunkSum(
                thetaDeg.data() + done, m, std::min(kChunkTerms, count - done)));
        }
    }
    return sums;
}

// The non-overlapping sums: n / m - 1 terms per size, few enough for a plain strided loop.
std::vector<long double> nonOverlappingSums(const Eigen::Ref<const Eigen::VectorXd>& thetaDeg,
                                            const std::vector<long long>& sizes) {
    const Eigen::Index n = thetaDeg.size() - 1;
    std::vector<long double> sums;
    for (const long long size : sizes) {
        const auto m = static_cast<Eigen::Index>(size);
        long double sum = 0.0L;
        for (Eigen::Index j = 0; j < termCount(n, m, false); ++j) {
            const double d =
                (thetaDeg((j + 2) * m) - 2.0 * thetaDeg((j + 1) * m)) + thetaDeg(j * m);
            sum += static_cast<long double>(d * d);
        }
        sums.push_back(sum);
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

// ln Gamma(a) for a > 0. std::lgamma also writes the sign of Gamma to the global signgam, a
// data race when curves are computed on several threads (ThreadSanitizer reports it);
// lgamma_r (glibc, POSIX.1-2008 XSI) returns the same value with the sign in a local.
double logGamma(double a) {
    int sign = 0;
    return ::lgamma_r(a, &sign);
}

// Regularized lower incomplete gamma P(a, x) for a > 0, x >= 0 (Numerical Recipes 6.2).
double regularizedLowerGamma(double a, double x) {
    if (x <= 0.0) {
        return 0.0;
    }
    constexpr double kEpsilon = 1e-15;
    constexpr int kMaxTerms = 100000;
    const double logPrefactor = -x + a * std::log(x) - logGamma(a);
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

// Allan curves of several channels of one length, one channel at a time in one angle buffer:
// a fresh buffer for every channel would cost more in page faults (tens of ms per 10^7
// samples) than reading the rates again.
class AllanCurveMaker {
public:
    AllanCurveMaker(Eigen::Index sampleCount, double fsHz, const AllanOptions& options,
                    bool overlapping)
        : fsHz_(fsHz)
        , options_(options)
        , overlapping_(overlapping)
        , sizes_(allanClusterSizes(sampleCount, fsHz, options))
        , thetaDeg_(hugePagedVector(sampleCount + 1)) {}

    // rateAt(k) is the rate of sample k [deg/s]; spread its mean, minimum and maximum.
    template <typename RateAt> AllanCurve curve(const RateAt& rateAt, const ChannelSpread& spread) {
        requireNotConstant(spread.minDps, spread.maxDps);
        fillAngleSeries(rateAt, spread.meanDps());
        const Eigen::Index n = thetaDeg_.size() - 1;
        const std::vector<long double> sums = overlapping_ ? overlappingSums(thetaDeg_, sizes_)
                                                           : nonOverlappingSums(thetaDeg_, sizes_);
        AllanCurve curve;
        for (std::size_t i = 0; i < sizes_.size(); ++i) {
            const long long clusterSize = sizes_[i];
            const auto m = static_cast<Eigen::Index>(clusterSize);
            const double tauS = static_cast<double>(m) / fsHz_;
            const Eigen::Index terms = termCount(n, m, overlapping_);
            const double avarDps2 =
                static_cast<double>(sums[i] / (2.0L * static_cast<long double>(tauS * tauS) *
                                               static_cast<long double>(terms)));
            const double edf = overlapping_
                                   ? overlappingAllanEdf(n, clusterSize, options_.confidenceNoise)
                                   : static_cast<double>(terms);
            appendPoint(curve, clusterSize, fsHz_, avarDps2, edf);
        }
        return curve;
    }

private:
    // theta_k = T sum_{j<k} (y_j - mean y), k = 0..n. Removing the mean changes theta by a
    // ramp, which second differences cancel, and keeps theta (hence the rounding of its
    // differences) small whatever the rate's offset; the running sum is long double so that
    // long records do not drift.
    template <typename RateAt> void fillAngleSeries(const RateAt& rateAt, double meanDps) {
        const long double samplePeriodS = 1.0L / static_cast<long double>(fsHz_);
        long double sumDps = 0.0L;
        thetaDeg_(0) = 0.0;
        for (Eigen::Index k = 0; k + 1 < thetaDeg_.size(); ++k) {
            sumDps += static_cast<long double>(rateAt(k) - meanDps);
            thetaDeg_(k + 1) = static_cast<double>(sumDps * samplePeriodS);
        }
    }

    double fsHz_;
    AllanOptions options_;
    bool overlapping_;
    std::vector<long long> sizes_;
    Eigen::VectorXd thetaDeg_;
};

AllanCurve allanDeviation(const Eigen::Ref<const Eigen::VectorXd>& rateDps, double fsHz,
                          const AllanOptions& options, bool overlapping) {
    requireSampleRate(fsHz);
    requireLength(rateDps.size());
    if (!rateDps.allFinite()) {
        throw std::invalid_argument("Allan deviation: the rates contain NaN or infinite values");
    }
    AllanCurveMaker maker(rateDps.size(), fsHz, options, overlapping);
    ChannelSpread spread;
    for (const double rate : rateDps) {
        spread.add(rate);
    }
    return maker.curve([&](Eigen::Index k) { return rateDps(k); }, spread);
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
    requireLength(recording.sampleCount());
    const Eigen::MatrixXd& rates = recording.ratesDps;
    const int gyros = recording.gyroCount();
    const double gyroWeight = 1.0 / gyros;
    const auto meanOfGyrosAt = [&](Eigen::Index k) { return rates.col(k).sum() * gyroWeight; };
    // Spreads of every gyro and of their mean in one pass over the samples (sample-major).
    std::vector<ChannelSpread> spreads(static_cast<std::size_t>(gyros) + 1);
    for (Eigen::Index k = 0; k < recording.sampleCount(); ++k) {
        for (int g = 0; g < gyros; ++g) {
            spreads[static_cast<std::size_t>(g)].add(rates(g, k));
        }
        spreads.back().add(meanOfGyrosAt(k));
    }
    // Channel c on thread c % threads, each thread with an angle buffer of its own: every
    // curve is computed exactly as by one thread, so the bits do not depend on the count.
    const int channels = gyros + 1;
    const int threads =
        std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, channels);
    std::vector<ChannelAllanCurve> curves(static_cast<std::size_t>(channels));
    const auto curvesOfThread = [&](int thread) {
        AllanCurveMaker maker(recording.sampleCount(), recording.fsHz, options, true);
        for (int c = thread; c < channels; c += threads) {
            auto& channel = curves[static_cast<std::size_t>(c)];
            const ChannelSpread& spread = spreads[static_cast<std::size_t>(c)];
            channel =
                c < gyros
                    ? ChannelAllanCurve{recording.channelLabel(c),
                                        maker.curve([&](Eigen::Index k) { return rates(c, k); },
                                                    spread)}
                    : ChannelAllanCurve{std::string(kMeanOfGyrosLabel),
                                        maker.curve(meanOfGyrosAt, spread)};
        }
    };
    std::vector<std::future<void>> others;
    for (int thread = 1; thread < threads; ++thread) {
        others.push_back(std::async(std::launch::async, curvesOfThread, thread));
    }
    curvesOfThread(0);
    for (std::future<void>& other : others) {
        other.get();
    }
    return curves;
}

} // namespace vgyro
