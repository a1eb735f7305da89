#pragma once
// The converged (steady-state) filter of a ScalarMeasurementModel, computed without data:
// the gain does not depend on the readings. Used for frequency responses and bandwidths.

#include "core/filters/scalar_measurement_model.hpp"

#include <optional>

namespace vgyro {

// Structure-preserving doubling (SDA: Chu, Fan and Lin 2005) on the Riccati equation of
// the measured states, P = (P^-1 + R^-1)^-1 + Q (F = I, and H = I on them): doubling k
// covers 2^k samples of the recursion, so it converges in tens of small matrix solves. The
// unmeasured states (the unobservable mean bias) never feed back into it; their gain follows
// in closed form, K_u = Q_um P^-1 (P prior). nullopt when the doubling does not converge,
// which happens when a direction of the measured states has no process noise: then the
// steady state is only reached in the limit, and the recursion's answer is the reference.
std::optional<ModalForm> steadyStateByDoubling(const ScalarMeasurementModel& model);

// Runs the covariance recursion sample by sample until the gain has converged (the
// engine's own criterion). Throws std::runtime_error if it has not within maxSamples.
ModalForm steadyStateByRecursion(const ScalarMeasurementModel& model, long long maxSamples);

// The doubling's steady state, or the recursion's where the doubling does not converge.
ModalForm convergedModalForm(const ScalarMeasurementModel& model, long long maxSamples);

} // namespace vgyro
