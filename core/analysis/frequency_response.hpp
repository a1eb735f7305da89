#pragma once
// Frequency response of the fusion filters from a rate common to all gyros to the fused
// estimate (paper eqs. 20-22): the continuous steady-state filter in closed form, and the
// discrete filter the data really sees (z = exp(j 2 pi f T)).

#include "core/filters/filter_options.hpp"
#include "core/filters/scalar_measurement_model.hpp"
#include "core/model/gyro_array.hpp"

#include <complex>
#include <optional>
#include <vector>

namespace vgyro {

class TransferFunction {
public:
    virtual ~TransferFunction() = default;
    virtual std::complex<double> at(double frequencyHz) const = 0;
    // Highest frequency at which the response is defined (Nyquist for a discrete one).
    virtual double maxFrequencyHz() const = 0;
};

// Continuous steady-state direct filter. With c = b + omega 1 the observed states,
// P_c R^-1 P_c = Q_c = diag(sigma_b^2) + sigma_omega^2 1 1^T and the rate gain is
// sigma_omega^2 1^T P_c^-1, so H(s) = sum_j r_j / (s + mu_j): first-order modes with
// mu_j^2 the eigenvalues of R^-1/2 Q_c R^-1/2 and residues
// r_j = sigma_omega^2 (u_j^T R^-1/2 1)^2 / mu_j (computed so that q_omega up to 1e12
// keeps the bias poles exact).
class ContinuousDirectResponse final : public TransferFunction {
public:
    ContinuousDirectResponse(const GyroArrayModel& array, double qOmega);
    std::complex<double> at(double frequencyHz) const override;
    double maxFrequencyHz() const override;
    // Poles of the modes a common rate excites (modes without residue are left out).
    const Eigen::VectorXd& polesRadPerS() const { return polesRadPerS_; }

private:
    Eigen::VectorXd polesRadPerS_;
    Eigen::VectorXd residues_;
};

// A converged discrete filter in modal form.
class DiscreteResponse final : public TransferFunction {
public:
    DiscreteResponse(const ModalForm& form, double fsHz);
    std::complex<double> at(double frequencyHz) const override;
    double maxFrequencyHz() const override { return 0.5 * fsHz_; }

private:
    Eigen::VectorXd eigenvalues_;
    Eigen::VectorXd commonGain_; // c_j g_j^T 1 per mode
    double directGain_;          // d^T 1
    double fsHz_;
};

// The discrete steady-state filters of the two models, from the steady-state Riccati
// equation solved by doubling (microseconds; filters/steady_state.hpp). Where the doubling
// does not converge, the covariance recursion runs instead, and std::runtime_error says when
// that has not converged within its sample budget either.
DiscreteResponse discreteDirectResponse(const GyroArrayModel& array, double qOmega,
                                        const FilterOptions& options = {});
DiscreteResponse discreteDifferencingResponse(const GyroArrayModel& array,
                                              const FilterOptions& options = {});

// docs/model.md: DC gain of the direct model = sigma_omega^2 / (sigma_omega^2 + s_b^2) with
// 1/s_b^2 = sum 1/sigma_bi^2 (1 when a gyro has no bias drift).
double directDcGainTheory(const GyroArrayModel& array, double qOmega);

struct BodeCurve {
    std::vector<double> frequencyHz;
    std::vector<double> magnitudeDb;
    std::vector<double> phaseDeg; // unwrapped, starting near 0 at low frequency
};

std::vector<double> logSpacedFrequencies(double minHz, double maxHz, int pointsPerDecade);
BodeCurve bode(const TransferFunction& response, const std::vector<double>& frequencyHz);

// The -3 dB bandwidth: the lowest frequency at which |H| is down to the half-power point
// |H(0)| / sqrt(2) (-3.0103 dB), searched from minHz up to the response's maximum frequency;
// nullopt when it never drops that far there.
std::optional<double> bandwidthHz(const TransferFunction& response, double minHz = 1e-6);

} // namespace vgyro
