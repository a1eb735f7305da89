#include "analysis/frequency_response.hpp"

#include "filters/differencing_filter.hpp"
#include "filters/direct_filter.hpp"
#include "filters/kalman_engine.hpp"
#include "model/units.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace vgyro {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
// Samples the covariance recursion may take to converge: 1e8 is hours at any fs in use
// and a few seconds of computation.
constexpr long long kMaxConvergenceSamples = 100'000'000;

double sigmaOmegaSquared(double qOmega) {
    const double sigma = units::qOmegaToSigmaOmegaDpsPerSqrtS(qOmega);
    return sigma * sigma;
}

} // namespace

ContinuousDirectResponse::ContinuousDirectResponse(const GyroArrayModel& array, double qOmega) {
    validateQOmega(qOmega);
    const Eigen::MatrixXd r = array.measurementPsd();
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> rEig(r);
    const Eigen::MatrixXd rInvSqrt = rEig.operatorInverseSqrt();
    const double sigma2 = sigmaOmegaSquared(qOmega);
    const auto n = r.rows();
    const Eigen::MatrixXd qc =
        Eigen::MatrixXd(array.biasPsd().asDiagonal()) + sigma2 * Eigen::MatrixXd::Ones(n, n);
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(rInvSqrt * qc * rInvSqrt);
    // A gyro without drift makes Q_c singular: a pole at 0 with no residue left in it.
    const double floor = eig.eigenvalues().maxCoeff() * 1e-30;
    polesRadPerS_ = eig.eigenvalues().cwiseMax(floor).cwiseSqrt();
    const Eigen::VectorXd u =
        eig.eigenvectors().transpose() * (rInvSqrt * Eigen::VectorXd::Ones(n));
    residues_ = sigma2 * u.cwiseAbs2().cwiseQuotient(polesRadPerS_);
}

std::complex<double> ContinuousDirectResponse::at(double frequencyHz) const {
    const std::complex<double> s(0.0, kTwoPi * frequencyHz);
    std::complex<double> h = 0.0;
    for (Eigen::Index j = 0; j < polesRadPerS_.size(); ++j) {
        h += residues_(j) / (s + polesRadPerS_(j));
    }
    return h;
}

double ContinuousDirectResponse::maxFrequencyHz() const {
    // Two decades above the fastest pole: the response has rolled off long before.
    return 100.0 * polesRadPerS_.maxCoeff() / kTwoPi;
}

DiscreteResponse::DiscreteResponse(const ModalForm& form, double fsHz)
    : eigenvalues_(form.eigenvalues)
    , commonGain_(form.modalOutput.cwiseProduct(form.modalInput.rowwise().sum()))
    , directGain_(form.outputFromReading.sum())
    , fsHz_(fsHz) {}

std::complex<double> DiscreteResponse::at(double frequencyHz) const {
    const std::complex<double> zInv = std::polar(1.0, -kTwoPi * frequencyHz / fsHz_);
    std::complex<double> h = directGain_;
    for (Eigen::Index j = 0; j < eigenvalues_.size(); ++j) {
        if (commonGain_(j) != 0.0) {
            h += commonGain_(j) / (1.0 - eigenvalues_(j) * zInv);
        }
    }
    return h;
}

DiscreteResponse discreteDirectResponse(const GyroArrayModel& array, double qOmega,
                                        const FilterOptions& options) {
    return DiscreteResponse(
        convergedModalForm(directModel(array, qOmega, options), kMaxConvergenceSamples),
        array.fsHz());
}

DiscreteResponse discreteDifferencingResponse(const GyroArrayModel& array,
                                              const FilterOptions& options) {
    return DiscreteResponse(
        convergedModalForm(differencingModel(array, options), kMaxConvergenceSamples),
        array.fsHz());
}

double directDcGainTheory(const GyroArrayModel& array, double qOmega) {
    validateQOmega(qOmega);
    const Eigen::VectorXd biasPsd = array.biasPsd();
    if ((biasPsd.array() == 0.0).any()) {
        return 1.0;
    }
    const double sb2 = 1.0 / biasPsd.cwiseInverse().sum();
    const double sigma2 = sigmaOmegaSquared(qOmega);
    return sigma2 / (sigma2 + sb2);
}

std::vector<double> logSpacedFrequencies(double minHz, double maxHz, int pointsPerDecade) {
    if (!(minHz > 0.0) || !(maxHz > minHz) || pointsPerDecade < 1) {
        throw std::invalid_argument("frequency grid needs 0 < min < max and >= 1 point per decade");
    }
    const double decades = std::log10(maxHz / minHz);
    const auto count = static_cast<std::size_t>(std::ceil(decades * pointsPerDecade)) + 1;
    std::vector<double> f(count);
    for (std::size_t i = 0; i < count; ++i) {
        f[i] = minHz *
               std::pow(10.0, decades * static_cast<double>(i) / static_cast<double>(count - 1));
    }
    return f;
}

BodeCurve bode(const TransferFunction& response, const std::vector<double>& frequencyHz) {
    BodeCurve curve;
    curve.frequencyHz = frequencyHz;
    double previousPhaseDeg = 0.0;
    for (std::size_t i = 0; i < frequencyHz.size(); ++i) {
        const std::complex<double> h = response.at(frequencyHz[i]);
        curve.magnitudeDb.push_back(20.0 * std::log10(std::abs(h)));
        double phaseDeg = std::arg(h) * 180.0 / std::numbers::pi;
        if (i > 0) {
            phaseDeg += 360.0 * std::round((previousPhaseDeg - phaseDeg) / 360.0);
        }
        curve.phaseDeg.push_back(phaseDeg);
        previousPhaseDeg = phaseDeg;
    }
    return curve;
}

std::optional<double> bandwidthHz(const TransferFunction& response, double minHz) {
    const double dc = std::abs(response.at(0.0));
    const double threshold = dc * std::pow(10.0, -3.0 / 20.0);
    const double maxHz = response.maxFrequencyHz();
    if (!(dc > 0.0) || !(maxHz > minHz)) {
        return std::nullopt;
    }
    const std::vector<double> grid = logSpacedFrequencies(minHz, maxHz, 50);
    for (std::size_t i = 1; i < grid.size(); ++i) {
        if (std::abs(response.at(grid[i])) <= threshold) {
            double lo = grid[i - 1];
            double hi = grid[i];
            for (int iteration = 0; iteration < 60; ++iteration) {
                const double mid = std::sqrt(lo * hi);
                (std::abs(response.at(mid)) <= threshold ? hi : lo) = mid;
            }
            return std::sqrt(lo * hi);
        }
    }
    return std::nullopt;
}

} // namespace vgyro
