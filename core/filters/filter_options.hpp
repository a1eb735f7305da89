#pragma once
// Options shared by the fusion filters: initial state and covariance, fast path.

namespace vgyro {

enum class InitialStateMode {
    Zero,        // all states 0, as in the paper (its Fig. 13 shows the convergence)
    FirstSample, // biases 0, rate = mean of the first sample (direct model)
};

struct FilterOptions {
    // FirstSample by default: from zero, the initial rate error would be shared between the
    // rate and the (unobservable) mean bias in the ratio of P0, and the mean bias would keep
    // its share for as long as the bias drift allows (a lasting offset of the estimate).
    InitialStateMode initialState = InitialStateMode::FirstSample;
    double initialBiasVarianceDps2 = 1.0;   // P0 of each bias [(deg/s)^2]
    double initialRateVarianceDps2 = 100.0; // P0 of the rate (direct model) [(deg/s)^2]
    // Switch to the steady-state (modal) form once the gain has converged. Off: always
    // run the time-varying filter (for checks and benchmarks).
    bool steadyStateFastPath = true;
};

// Throws std::invalid_argument when a variance is not finite and >= 0 (0: the paper's start).
void validate(const FilterOptions& options);

} // namespace vgyro
