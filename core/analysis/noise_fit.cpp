#include "core/analysis/noise_fit.hpp"

#include "core/model/gyro_array.hpp"
#include "core/model/units.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace vgyro {
namespace {

// Flicker (bias instability) ADEV plateau = sqrt(2 ln 2 / pi) B = 0.664 B (IEEE Std 952).
constexpr double kBiasInstabilityFactor = 0.664;
constexpr double kRrwReadTauS = 3.0;
// First differences per block of the ARW correlation's sums: 16 gyros take 256 KiB.
constexpr Eigen::Index kDifferenceBlock = 2048;

void requirePositiveFinite(double value, const char* what, std::size_t index) {
    if (!(value > 0.0) || !std::isfinite(value)) {
        std::ostringstream msg;
        msg << "noise fit: " << what << " at point " << index + 1 << " is " << value
            << "; a log-log fit needs values > 0 (a constant or quantised record has ADEV 0)";
        throw std::invalid_argument(msg.str());
    }
}

// Indices first .. last (inclusive) of the curve.
struct PointRun {
    std::size_t first = 0;
    std::size_t last = 0;
    std::size_t size() const { return last - first + 1; }
};

// The longest run of consecutive points with |slope - target| <= tolerance, of >= 2 points.
std::optional<PointRun> longestSlopeRun(const std::vector<double>& slopes, double target,
                                        double tolerance) {
    std::optional<PointRun> best;
    bool inRun = false;
    std::size_t runStart = 0;
    for (std::size_t i = 0; i <= slopes.size(); ++i) {
        const bool inside = i < slopes.size() && std::abs(slopes[i] - target) <= tolerance;
        if (inside && !inRun) {
            inRun = true;
            runStart = i;
        }
        if (!inside && inRun) {
            const PointRun run{runStart, i - 1};
            if (run.size() >= 2 && (!best || run.size() > best->size())) {
                best = run;
            }
            inRun = false;
        }
    }
    return best;
}

PointRun pointsWithin(const AllanCurve& curve, const TauBounds& bounds, const char* term) {
    if (!(bounds.minTauS > 0.0) || !(bounds.maxTauS >= bounds.minTauS) ||
        !std::isfinite(bounds.maxTauS)) {
        throw std::invalid_argument(std::string("noise fit: the ") + term +
                                    " region needs 0 < min tau <= max tau, both finite");
    }
    const auto begin = std::lower_bound(curve.tauS.begin(), curve.tauS.end(), bounds.minTauS);
    const auto end = std::upper_bound(begin, curve.tauS.end(), bounds.maxTauS);
    if (begin == end) {
        std::ostringstream msg;
        msg << "noise fit: no curve point in the " << term << " region " << bounds.minTauS << " .. "
            << bounds.maxTauS << " s";
        throw std::invalid_argument(msg.str());
    }
    const auto first = static_cast<std::size_t>(begin - curve.tauS.begin());
    return {first, first + static_cast<std::size_t>(end - begin) - 1};
}

// The run to fit: the caller's bounds, else the automatic slope search.
std::optional<PointRun> regionFor(const AllanCurve& curve, const std::vector<double>& slopes,
                                  const std::optional<TauBounds>& fixed, double targetSlope,
                                  double tolerance, const char* term) {
    if (fixed) {
        return pointsWithin(curve, *fixed, term);
    }
    return longestSlopeRun(slopes, targetSlope, tolerance);
}

// Least squares of log sigma = log A + slope log(tau / tauRef) with the slope fixed:
// log A is the mean of log sigma - slope log(tau / tauRef); returns A = sigma(tauRef).
double fixedSlopeLineAt(const AllanCurve& curve, const PointRun& run, double slope,
                        double tauRefS) {
    double sumLog = 0.0;
    for (std::size_t i = run.first; i <= run.last; ++i) {
        sumLog += std::log(curve.adevDps[i]) - slope * std::log(curve.tauS[i] / tauRefS);
    }
    return std::exp(sumLog / static_cast<double>(run.size()));
}

// Fully correlated errors of ln ADEV (see RrwFit): the mean of their standard deviations.
std::optional<double> fittedLineUncertainty(const AllanCurve& curve, const PointRun& run,
                                            long long sampleCount) {
    const bool fromSamples = sampleCount > 0 && curve.clusterSize.size() == curve.tauS.size();
    if (!fromSamples && curve.edf.size() != curve.tauS.size()) {
        return std::nullopt;
    }
    double sum = 0.0;
    for (std::size_t i = run.first; i <= run.last; ++i) {
        const double edf = fromSamples ? overlappingAllanEdf(sampleCount, curve.clusterSize[i],
                                                             AllanConfidenceNoise::RandomWalkFm)
                                       : curve.edf[i];
        sum += 1.0 / std::sqrt(2.0 * edf);
    }
    return sum / static_cast<double>(run.size());
}

// Local slope of sqrt(N^2 / tau + K^2 tau / 3) is 1/2 - tolerance where the RRW term is
// (1 - tolerance) / tolerance times the ARW one, i.e. at tau = sqrt(that ratio) times the
// crossover sqrt(3) N / K. kMinRrwPoints points from there, on the curve's tau spacing,
// and the longest cluster time is about half the record.
double recordNeededForRrwS(double arwDps, double rrwDps, double tolerance, double tauRatio) {
    const double crossoverS = std::sqrt(3.0) * arwDps / rrwDps;
    const double slopeStartS = std::sqrt((1.0 - tolerance) / tolerance) * crossoverS;
    return 2.0 * slopeStartS * std::pow(tauRatio, static_cast<double>(kMinRrwPoints - 1));
}

std::string hoursText(double seconds) {
    std::ostringstream text;
    text.precision(2);
    text << seconds / 3600.0 << " h";
    return text.str();
}

// Why there is no RRW line, and how long a record would give one.
void explainMissingRrw(const AllanCurve& curve, const NoiseFitOptions& options, NoiseFit& fit) {
    const std::size_t last = curve.tauS.size() - 1;
    const double tauRatio = curve.tauS[last] / curve.tauS[last - 1];
    const double tauLastS = curve.tauS[last];
    if (!fit.arw) {
        fit.rrwMissingReason = "record too short for RRW: no +1/2 slope of " +
                               std::to_string(kMinRrwPoints) + " points (nor an ARW line to " +
                               "tell how long a record would need to be)";
        return;
    }
    const double n = fit.arw->arwDpsPerSqrtHz;
    const double excess = curve.adevDps[last] * curve.adevDps[last] - n * n / tauLastS;
    // The rise above the ARW line at the last point gives K; without a rise K is below
    // what the last point could show, so the record needs to be longer than that.
    const double showableRrw = std::sqrt(3.0) * n / tauLastS;
    const double rrw = excess > 0.0 ? std::sqrt(3.0 * excess / tauLastS) : showableRrw;
    const double neededS = recordNeededForRrwS(n, rrw, options.slopeTolerance, tauRatio);
    // The longest cluster is about half the record: when that already reaches far enough,
    // the run is missing because the few-degree-of-freedom points at long tau scatter.
    if (excess > 0.0 && neededS <= 2.0 * tauLastS) {
        fit.rrwMissingReason = "no " + std::to_string(kMinRrwPoints) +
                               " consecutive points on the +1/2 slope within the tolerance: the "
                               "long-tau points scatter (--rrw-region fixes the region, "
                               "--slope-tolerance widens it)";
        return;
    }
    fit.rrwRecordNeededS = neededS;
    fit.rrwMissingReason = std::string("record too short for RRW: need ") +
                           (excess > 0.0 ? "about " : "well over ") +
                           hoursText(*fit.rrwRecordNeededS) + " (" + std::to_string(kMinRrwPoints) +
                           " points on the +1/2 slope)";
}

TauRegion regionOf(const AllanCurve& curve, const PointRun& run) {
    return {curve.tauS[run.first], curve.tauS[run.last], run.size()};
}

// The lowest point, when it is a true minimum inside the curve (not at either end). It is
// a flicker floor when it lies in a flat run (|slope| <= tolerance) wider than where the ARW
// and RRW lines alone cross: their slope 1/2 (r - 1) / (r + 1), r = (tau / tau_c)^2, is
// within the tolerance t over a tau ratio of (1 + 2t) / (1 - 2t) (1.86 for 0.15); a floor
// must be flat over twice that in log tau. Else the minimum is only an upper bound.
std::optional<BiasInstabilityFit>
biasInstabilityOf(const AllanCurve& curve, const std::vector<double>& slopes, double tolerance) {
    const auto lowest = std::min_element(curve.adevDps.begin(), curve.adevDps.end());
    if (lowest == curve.adevDps.begin() || lowest == curve.adevDps.end() - 1) {
        return std::nullopt;
    }
    const auto at = static_cast<std::size_t>(lowest - curve.adevDps.begin());
    std::size_t first = at;
    std::size_t last = at;
    while (first > 0 && std::abs(slopes[first - 1]) <= tolerance) {
        --first;
    }
    while (last + 1 < slopes.size() && std::abs(slopes[last + 1]) <= tolerance) {
        ++last;
    }
    const double crossingRatio = (1.0 + 2.0 * tolerance) / (1.0 - 2.0 * tolerance);
    const bool flat = curve.tauS[last] / curve.tauS[first] >= crossingRatio * crossingRatio;
    const double biasDps = *lowest / kBiasInstabilityFactor;
    return BiasInstabilityFit{biasDps, units::dpsToDegPerHour(biasDps), curve.tauS[at], !flat};
}

// Root sum of squares of a centred channel; 0 would make its correlations 0 / 0.
double channelNorm(double sumOfSquares, const Recording& recording, Eigen::Index i) {
    if (!(sumOfSquares > 0.0)) {
        throw std::invalid_argument(
            "ARW correlation: channel " + std::to_string(i + 1) +
            " has no sample-to-sample change (constant or too short)" +
            (recording.channelNames.empty()
                 ? std::string()
                 : " ('" + recording.channelNames[static_cast<std::size_t>(i)] + "')"));
    }
    return std::sqrt(sumOfSquares);
}

// A sum of many equally sized matrices, added pairwise: level l holds the sum of 2^l of them,
// so each of b terms goes through about log2(b) additions, not up to b as in a running sum.
class PairwiseMatrixSum {
public:
    void add(Eigen::MatrixXd term) {
        for (std::optional<Eigen::MatrixXd>& level : levels_) {
            if (!level) {
                level = std::move(term);
                return;
            }
            term += *level;
            level.reset();
        }
        levels_.emplace_back(std::move(term));
    }
    // The levels from the smallest up (empty sum: a rows x cols zero).
    Eigen::MatrixXd total(Eigen::Index rows, Eigen::Index cols) const {
        Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(rows, cols);
        for (const std::optional<Eigen::MatrixXd>& level : levels_) {
            if (level) {
                sum += *level;
            }
        }
        return sum;
    }

private:
    std::vector<std::optional<Eigen::MatrixXd>> levels_;
};

// Scatter matrix sum_t (d_t - m)(d_t - m)^T of the first differences d_t = y_{t+1} - y_t about
// their mean m, without holding them: blocks of kDifferenceBlock differences, each shifted by
// c = (y_last - y_first) / (K - 1) (the mean of the exact differences, so the shifted ones are
// centred to rounding), give sum (d - c)(d - c)^T and sum (d - c), added pairwise over the
// blocks; the exact shift-free result is then sum (d - c)(d - c)^T - s s^T / (K - 1) with
// s = sum (d - c), a correction of the order of the rounding. Each entry carries at most about
// (kDifferenceBlock + log2(blocks) + 4) roundings of the sum of |(d_i - c_i)(d_j - c_j)|.
Eigen::MatrixXd differenceScatter(const Eigen::MatrixXd& rates) {
    const Eigen::Index gyros = rates.rows();
    const Eigen::Index differences = rates.cols() - 1;
    if (differences < 1) {
        return Eigen::MatrixXd::Zero(gyros, gyros);
    }
    const Eigen::VectorXd shift =
        (rates.col(differences) - rates.col(0)) / static_cast<double>(differences);
    PairwiseMatrixSum products;
    PairwiseMatrixSum sums;
    Eigen::MatrixXd block(gyros, kDifferenceBlock);
    for (Eigen::Index first = 0; first < differences; first += kDifferenceBlock) {
        const Eigen::Index length = std::min(kDifferenceBlock, differences - first);
        auto shifted = block.leftCols(length);
        shifted = rates.middleCols(first + 1, length) - rates.middleCols(first, length);
        shifted.colwise() -= shift;
        Eigen::MatrixXd product(gyros, gyros);
        product.noalias() = shifted * shifted.transpose();
        products.add(std::move(product));
        sums.add(shifted.rowwise().sum());
    }
    const Eigen::VectorXd offset = sums.total(gyros, 1);
    return products.total(gyros, gyros) -
           offset * offset.transpose() / static_cast<double>(differences);
}

} // namespace

std::vector<double> logLogSlopes(const AllanCurve& curve) {
    const std::size_t size = curve.tauS.size();
    if (size < 2 || curve.adevDps.size() != size) {
        throw std::invalid_argument("noise fit: the curve needs at least 2 points and one ADEV "
                                    "per tau");
    }
    std::vector<double> logTau(size);
    std::vector<double> logAdev(size);
    for (std::size_t i = 0; i < size; ++i) {
        requirePositiveFinite(curve.tauS[i], "tau", i);
        requirePositiveFinite(curve.adevDps[i], "ADEV", i);
        logTau[i] = std::log(curve.tauS[i]);
        logAdev[i] = std::log(curve.adevDps[i]);
    }
    std::vector<double> slopes(size);
    for (std::size_t i = 0; i < size; ++i) {
        const std::size_t before = i == 0 ? 0 : i - 1;
        const std::size_t after = i + 1 == size ? i : i + 1;
        slopes[i] = (logAdev[after] - logAdev[before]) / (logTau[after] - logTau[before]);
    }
    return slopes;
}

NoiseFit fitNoise(const AllanCurve& curve, const NoiseFitOptions& options) {
    if (!(options.slopeTolerance > 0.0 && options.slopeTolerance < 0.5)) {
        throw std::invalid_argument("noise fit: the slope tolerance must lie in (0, 0.5)");
    }
    const std::vector<double> slopes = logLogSlopes(curve);
    NoiseFit fit;
    if (const auto run =
            regionFor(curve, slopes, options.arwRegion, -0.5, options.slopeTolerance, "ARW")) {
        const double arw = fixedSlopeLineAt(curve, *run, -0.5, 1.0);
        fit.arw = ArwFit{arw, units::arwToDegPerSqrtHour(arw), regionOf(curve, *run)};
    }
    std::optional<PointRun> rrwRun =
        regionFor(curve, slopes, options.rrwRegion, 0.5, options.slopeTolerance, "RRW");
    if (rrwRun && rrwRun->size() < kMinRrwPoints) {
        if (options.rrwRegion) {
            std::ostringstream msg;
            msg << "noise fit: the RRW region " << options.rrwRegion->minTauS << " .. "
                << options.rrwRegion->maxTauS << " s holds " << rrwRun->size()
                << " curve point(s); an RRW line needs at least " << kMinRrwPoints;
            throw std::invalid_argument(msg.str());
        }
        rrwRun.reset();
    }
    if (rrwRun) {
        const double rrw = fixedSlopeLineAt(curve, *rrwRun, 0.5, kRrwReadTauS);
        fit.rrw = RrwFit{rrw, units::rrwToDegPerHourPerSqrtHour(rrw), regionOf(curve, *rrwRun),
                         fittedLineUncertainty(curve, *rrwRun, options.sampleCount)};
    } else {
        explainMissingRrw(curve, options, fit);
    }
    fit.biasInstability = biasInstabilityOf(curve, slopes, options.slopeTolerance);
    return fit;
}

Eigen::MatrixXd arwCorrelation(const Recording& recording) {
    recording.validate();
    const Eigen::MatrixXd scatter = differenceScatter(recording.ratesDps);
    Eigen::VectorXd inverseNorms(recording.gyroCount());
    for (Eigen::Index i = 0; i < inverseNorms.size(); ++i) {
        inverseNorms(i) = 1.0 / channelNorm(scatter(i, i), recording, i);
    }
    Eigen::MatrixXd correlation = inverseNorms.asDiagonal() * scatter * inverseNorms.asDiagonal();
    correlation.diagonal().setOnes(); // exactly 1, not 1 +- rounding
    correlation = 0.5 * (correlation + correlation.transpose()).eval();
    validateCorrelationMatrix(correlation, recording.gyroCount());
    return correlation;
}

} // namespace vgyro
