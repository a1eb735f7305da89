#include "core/analysis/frequency_response.hpp"

#include "core/filters/differencing_filter.hpp"
#include "core/filters/direct_filter.hpp"
#include "core/filters/steady_state.hpp"
#include "core/model/units.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace vgyro {

namespace {

// Samples the covariance recursion may take to converge where the doubling does not: 1e8
// is hours at any fs in use and a few seconds of computation.
constexpr long long kMaxConvergenceSamples = 100'000'000;

double sigmaOmegaSquared(double qOmega) {
    const double sigma = units::qOmegaToSigmaOmegaDpsPerSqrtS(qOmega);
    return sigma * sigma;
}

} // namespace

namespace {

// Roots of the secular equation 1 + rho sum_i c_i / (d_i - lambda) = 0 (d ascending and
// distinct, c > 0): the eigenvalues of D + rho z z^T, one in each (d_i, d_i+1) and the last
// in (d_n, d_n + rho sum c], where the function rises from -inf to +inf.
Eigen::VectorXd secularRoots(const std::vector<double>& d, const std::vector<double>& c,
                             double rho) {
    const auto secular = [&](double lambda) {
        double sum = 0.0;
        for (std::size_t i = 0; i < d.size(); ++i) {
            sum += c[i] / (d[i] - lambda);
        }
        return 1.0 + rho * sum;
    };
    double cSum = 0.0;
    for (const double ci : c) {
        cSum += ci;
    }
    Eigen::VectorXd roots(static_cast<Eigen::Index>(d.size()));
    for (std::size_t g = 0; g < d.size(); ++g) {
        double lo = d[g];
        double hi = g + 1 < d.size() ? d[g + 1] : d[g] + rho * cSum * (1.0 + 1e-9);
        for (int iteration = 0; iteration < 2000; ++iteration) {
            const double mid = 0.5 * (lo + hi);
            if (mid <= lo || mid >= hi) {
                break;
            }
            (secular(mid) < 0.0 ? lo : hi) = mid;
        }
        roots(static_cast<Eigen::Index>(g)) = 0.5 * (lo + hi);
    }
    return roots;
}

} // namespace

ContinuousDirectResponse::ContinuousDirectResponse(const GyroArrayModel& array, double qOmega) {
    validateQOmega(qOmega);
    // Y = R^-1/2 Q_c R^-1/2 = A + rho u u^T with A = R^-1/2 diag(sigma_b^2) R^-1/2,
    // u = R^-1/2 1 and rho = sigma_omega^2, which can be 1e18 times larger than A: one
    // eigensolver on Y would lose every small eigenvalue (the bias poles). So A is
    // diagonalised alone and Y's eigenvalues come from the secular equation; with
    // v_j = (D - lambda_j)^-1 z / |.| (z = V^T u) the residues are
    // r_j = 1 / (rho mu_j sum_i z_i^2 / (d_i - lambda_j)^2).
    const Eigen::MatrixXd r = array.measurementPsd();
    const Eigen::MatrixXd rInvSqrt =
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(r).operatorInverseSqrt();
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(
        rInvSqrt * Eigen::MatrixXd(array.biasPsd().asDiagonal()) * rInvSqrt);
    const Eigen::VectorXd z =
        eig.eigenvectors().transpose() * (rInvSqrt * Eigen::VectorXd::Ones(r.rows()));
    const double rho = sigmaOmegaSquared(qOmega);

    // Deflation: equal eigenvalues of A (identical gyros) pool their weight into one; a
    // direction without weight is an eigenvector of Y that the common rate never excites.
    const Eigen::VectorXd& a = eig.eigenvalues();
    const double scale = std::max(a.cwiseAbs().maxCoeff(), std::numeric_limits<double>::min());
    const double weightFloor = 1e-30 * z.squaredNorm();
    std::vector<double> d;
    std::vector<double> c;
    for (Eigen::Index i = 0; i < a.size(); ++i) {
        if (!d.empty() && a(i) - d.back() <= 1e-12 * scale) {
            c.back() += z(i) * z(i);
        } else {
            d.push_back(std::max(a(i), 0.0));
            c.push_back(z(i) * z(i));
        }
    }
    std::vector<double> dWeighted;
    std::vector<double> cWeighted;
    for (std::size_t g = 0; g < d.size(); ++g) {
        if (c[g] > weightFloor) {
            dWeighted.push_back(d[g]);
            cWeighted.push_back(c[g]);
        }
    }
    const Eigen::VectorXd lambda = secularRoots(dWeighted, cWeighted, rho);
    polesRadPerS_ = lambda.cwiseSqrt();
    residues_.resize(lambda.size());
    for (Eigen::Index j = 0; j < lambda.size(); ++j) {
        double sum = 0.0;
        for (std::size_t i = 0; i < dWeighted.size(); ++i) {
            const double gap = dWeighted[i] - lambda(j);
            sum += cWeighted[i] / (gap * gap);
        }
        residues_(j) = 1.0 / (rho * polesRadPerS_(j) * sum);
    }
}

std::complex<double> ContinuousDirectResponse::at(double frequencyHz) const {
    const std::complex<double> s(0.0, units::kRadPerCycle * frequencyHz);
    std::complex<double> h = 0.0;
    for (Eigen::Index j = 0; j < polesRadPerS_.size(); ++j) {
        h += residues_(j) / (s + polesRadPerS_(j));
    }
    return h;
}

double ContinuousDirectResponse::maxFrequencyHz() const {
    // Two decades above the fastest pole: the response has rolled off long before.
    return 100.0 * polesRadPerS_.maxCoeff() / units::kRadPerCycle;
}

DiscreteResponse::DiscreteResponse(const ModalForm& form, double fsHz)
    : eigenvalues_(form.eigenvalues)
    , commonGain_(form.modalOutput.cwiseProduct(form.modalInput.rowwise().sum()))
    , directGain_(form.outputFromReading.sum())
    , fsHz_(fsHz) {}

std::complex<double> DiscreteResponse::at(double frequencyHz) const {
    const std::complex<double> zInv = std::polar(1.0, -units::kRadPerCycle * frequencyHz / fsHz_);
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
    if (!(minHz > 0.0) || !(maxHz > minHz) || !std::isfinite(maxHz) || pointsPerDecade < 1) {
        throw std::invalid_argument(
            "frequency grid needs 0 < min < max < infinity and >= 1 point per decade");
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
    // Half power (-3.0103 dB), not exactly -3 dB: for a first-order low-pass the cut is then
    // at its corner, f = k / 2 pi (docs/model.md).
    const double threshold = dc / std::numbers::sqrt2;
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
