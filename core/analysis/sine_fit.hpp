#pragma once
// Least-squares fit of value(t) = amplitude * sin(2 pi f t + phase) + offset, at a known
// frequency or at the frequency that fits best within a range.

#include <Eigen/Core>

namespace vgyro {

struct SineFit {
    double amplitudeDps = 0.0;   // >= 0
    double phaseRad = 0.0;       // of amplitude * sin(2 pi f t + phase), wrapped to (-pi, pi]
    double offsetDps = 0.0;      // constant term
    double frequencyHz = 0.0;    // the frequency the fit was made at
    double residualRmsDps = 0.0; // sqrt(mean((value - fit)^2))
};

// Linear least squares on [sin, cos, 1] at frequencyHz. Throws std::invalid_argument when
// the sizes differ, there are fewer than 3 samples, a value is not finite, frequencyHz is
// not > 0, or the samples cannot tell sine, cosine and offset apart at that frequency
// (for example all samples at zeros of the sine). A span shorter than half a period is
// fitted anyway; such a fit is poorly determined and it is the caller's choice to use it.
SineFit fitSine(const Eigen::Ref<const Eigen::VectorXd>& timeS,
                const Eigen::Ref<const Eigen::VectorXd>& valueDps, double frequencyHz);

// The fit with the smallest residual over minFrequencyHz <= f <= maxFrequencyHz: a scan on a
// grid finer than the width of a spectral peak (1 / span), then a golden-section refinement
// of the deepest valleys to about 1e-6 relative. Costs about 8 * span * (max - min) fits.
// Throws as fitSine, and when 0 < min < max does not hold or the time stamps span zero.
SineFit fitSineEstimatedFrequency(const Eigen::Ref<const Eigen::VectorXd>& timeS,
                                  const Eigen::Ref<const Eigen::VectorXd>& valueDps,
                                  double minFrequencyHz, double maxFrequencyHz);

// phaseRad moved by whole turns into (-pi, pi].
double wrapPhaseRad(double phaseRad);

} // namespace vgyro
