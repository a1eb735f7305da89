#include "core/analysis/sine_fit.hpp"

#include "core/model/units.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace vgyro {
namespace {

// Grid steps per 1 / span: a spectral peak is about 1 / span wide, so its top falls at most
// 1/16 of that from a grid point and loses under 2 % of its depth there.
constexpr double kGridStepsPerPeakWidth = 8.0;
// Valleys of the grid refined: a true peak that lost depth to the grid may rank behind one
// or two near-equal ones, so refining only the deepest would miss it.
constexpr std::size_t kRefinedValleys = 3;
constexpr double kFrequencyRelativeTolerance = 1e-8;
// Beyond this the scan of a typical record would take hours: a mistaken range, not a request.
constexpr double kMaxGridIntervals = 1e7;

void validateSamples(const Eigen::Ref<const Eigen::VectorXd>& timeS,
                     const Eigen::Ref<const Eigen::VectorXd>& valueDps) {
    if (timeS.size() != valueDps.size()) {
        throw std::invalid_argument("sine fit: " + std::to_string(timeS.size()) +
                                    " time stamps for " + std::to_string(valueDps.size()) +
                                    " values");
    }
    if (timeS.size() < 3) {
        throw std::invalid_argument("sine fit needs at least 3 samples, got " +
                                    std::to_string(timeS.size()));
    }
    if (!timeS.allFinite() || !valueDps.allFinite()) {
        throw std::invalid_argument("sine fit: samples contain NaN or infinite values");
    }
}

// The linear problem at one frequency, on time centred at centreS so that the sine and
// cosine columns stay well apart from the constant column.
struct LinearFit {
    double sineDps = 0.0;
    double cosineDps = 0.0;
    double offsetDps = 0.0;
    double residualSumSquares = 0.0;
    bool determined = false; // false when the three columns are linearly dependent
};

// Taking the means out of the columns and the values removes the offset from the system,
// leaving 2 x 2 normal equations; much cheaper than a QR of the design matrix in the scan.
LinearFit solveAt(const Eigen::Ref<const Eigen::VectorXd>& timeS,
                  const Eigen::Ref<const Eigen::VectorXd>& valueDps, double centreS,
                  double frequencyHz) {
    const Eigen::ArrayXd angleRad = (timeS.array() - centreS) * (units::kRadPerCycle * frequencyHz);
    Eigen::ArrayXd sine = angleRad.sin();
    Eigen::ArrayXd cosine = angleRad.cos();
    const double meanSine = sine.mean();
    const double meanCosine = cosine.mean();
    const double meanValueDps = valueDps.mean();
    sine -= meanSine;
    cosine -= meanCosine;
    const Eigen::ArrayXd centredValueDps = valueDps.array() - meanValueDps;

    Eigen::Matrix2d gram;
    gram << (sine * sine).sum(), (sine * cosine).sum(), (sine * cosine).sum(),
        (cosine * cosine).sum();
    const Eigen::Vector2d projection((sine * centredValueDps).sum(),
                                     (cosine * centredValueDps).sum());
    const Eigen::ColPivHouseholderQR<Eigen::Matrix2d> qr(gram);
    const Eigen::Vector2d coefficients = qr.solve(projection);

    LinearFit fit;
    fit.sineDps = coefficients(0);
    fit.cosineDps = coefficients(1);
    fit.offsetDps = meanValueDps - fit.sineDps * meanSine - fit.cosineDps * meanCosine;
    fit.residualSumSquares =
        (centredValueDps - fit.sineDps * sine - fit.cosineDps * cosine).square().sum();
    fit.determined = qr.rank() == 2;
    return fit;
}

// a sin(w (t - tc)) + b cos(w (t - tc)) = A sin(w t + phase) with phase = atan2(b, a) - w tc.
SineFit toSineFit(const LinearFit& fit, double frequencyHz, double centreS,
                  Eigen::Index sampleCount) {
    SineFit sine;
    sine.amplitudeDps = std::hypot(fit.sineDps, fit.cosineDps);
    sine.phaseRad = wrapPhaseRad(std::atan2(fit.cosineDps, fit.sineDps) -
                                 units::kRadPerCycle * frequencyHz * centreS);
    sine.offsetDps = fit.offsetDps;
    sine.frequencyHz = frequencyHz;
    sine.residualRmsDps = std::sqrt(fit.residualSumSquares / static_cast<double>(sampleCount));
    return sine;
}

// Minimum of a function that is unimodal on [lowHz, highHz].
template <typename Cost>
double goldenSectionMinimum(const Cost& cost, double lowHz, double highHz) {
    const double shrink = (std::sqrt(5.0) - 1.0) / 2.0;
    double innerLowHz = highHz - shrink * (highHz - lowHz);
    double innerHighHz = lowHz + shrink * (highHz - lowHz);
    double innerLowCost = cost(innerLowHz);
    double innerHighCost = cost(innerHighHz);
    while (highHz - lowHz > kFrequencyRelativeTolerance * highHz) {
        if (innerLowCost < innerHighCost) {
            highHz = innerHighHz;
            innerHighHz = innerLowHz;
            innerHighCost = innerLowCost;
            innerLowHz = highHz - shrink * (highHz - lowHz);
            innerLowCost = cost(innerLowHz);
        } else {
            lowHz = innerLowHz;
            innerLowHz = innerHighHz;
            innerLowCost = innerHighCost;
            innerHighHz = lowHz + shrink * (highHz - lowHz);
            innerHighCost = cost(innerHighHz);
        }
    }
    return innerLowCost < innerHighCost ? innerLowHz : innerHighHz;
}

// Grid indices that are no higher than their neighbours, deepest first.
std::vector<std::size_t> deepestValleys(const std::vector<double>& cost, std::size_t count) {
    std::vector<std::size_t> valleys;
    for (std::size_t i = 0; i < cost.size(); ++i) {
        const bool belowLeft = i == 0 || cost[i] <= cost[i - 1];
        const bool belowRight = i + 1 == cost.size() || cost[i] <= cost[i + 1];
        if (belowLeft && belowRight) {
            valleys.push_back(i);
        }
    }
    std::sort(valleys.begin(), valleys.end(),
              [&cost](std::size_t a, std::size_t b) { return cost[a] < cost[b]; });
    valleys.resize(std::min(count, valleys.size()));
    return valleys;
}

} // namespace

double wrapPhaseRad(double phaseRad) {
    const double wrappedRad = std::remainder(phaseRad, units::kRadPerCycle); // in [-pi, pi]
    return wrappedRad <= -std::numbers::pi ? wrappedRad + units::kRadPerCycle : wrappedRad;
}

SineFit fitSine(const Eigen::Ref<const Eigen::VectorXd>& timeS,
                const Eigen::Ref<const Eigen::VectorXd>& valueDps, double frequencyHz) {
    validateSamples(timeS, valueDps);
    if (!(frequencyHz > 0.0) || !std::isfinite(frequencyHz)) {
        throw std::invalid_argument("sine fit: frequency must be > 0 Hz and finite");
    }
    const double centreS = timeS.mean();
    const LinearFit fit = solveAt(timeS, valueDps, centreS, frequencyHz);
    if (!fit.determined) {
        throw std::invalid_argument("sine fit: at " + std::to_string(frequencyHz) +
                                    " Hz the samples cannot separate sine, cosine and offset");
    }
    return toSineFit(fit, frequencyHz, centreS, timeS.size());
}

SineFit fitSineEstimatedFrequency(const Eigen::Ref<const Eigen::VectorXd>& timeS,
                                  const Eigen::Ref<const Eigen::VectorXd>& valueDps,
                                  double minFrequencyHz, double maxFrequencyHz) {
    validateSamples(timeS, valueDps);
    if (!(minFrequencyHz > 0.0) || !(maxFrequencyHz > minFrequencyHz) ||
        !std::isfinite(maxFrequencyHz)) {
        throw std::invalid_argument("sine fit: the frequency range must satisfy 0 < min < max");
    }
    const double spanS = timeS.maxCoeff() - timeS.minCoeff();
    if (!(spanS > 0.0)) {
        throw std::invalid_argument("sine fit: the time stamps span zero seconds");
    }

    const double centreS = timeS.mean();
    const auto residual = [&](double frequencyHz) {
        return solveAt(timeS, valueDps, centreS, frequencyHz).residualSumSquares;
    };
    const double rangeHz = maxFrequencyHz - minFrequencyHz;
    const double wantedIntervals = std::ceil(rangeHz * spanS * kGridStepsPerPeakWidth);
    if (!(wantedIntervals <= kMaxGridIntervals)) {
        throw std::invalid_argument("sine fit: the frequency range needs a scan of " +
                                    std::to_string(wantedIntervals) +
                                    " frequencies for this record; narrow it");
    }
    const auto intervals = static_cast<std::size_t>(std::max(2.0, wantedIntervals));
    const double stepHz = rangeHz / static_cast<double>(intervals);
    const auto gridHz = [&](std::size_t i) {
        return minFrequencyHz + stepHz * static_cast<double>(i);
    };
    std::vector<double> gridResidual(intervals + 1);
    for (std::size_t i = 0; i <= intervals; ++i) {
        gridResidual[i] = residual(gridHz(i));
    }

    double bestHz = minFrequencyHz;
    double bestResidual = gridResidual.front();
    for (const std::size_t valley : deepestValleys(gridResidual, kRefinedValleys)) {
        const double lowHz = gridHz(valley == 0 ? 0 : valley - 1);
        const double highHz = gridHz(std::min(valley + 1, intervals));
        const double refinedHz = goldenSectionMinimum(residual, lowHz, highHz);
        // The grid point stays a candidate in case the valley is not unimodal.
        for (const double candidateHz : {refinedHz, gridHz(valley)}) {
            const double candidateResidual = residual(candidateHz);
            if (candidateResidual < bestResidual) {
                bestHz = candidateHz;
                bestResidual = candidateResidual;
            }
        }
    }
    return fitSine(timeS, valueDps, bestHz);
}

} // namespace vgyro
