#pragma once
// The true input rate omega(t) fed to a simulated gyro array.

#include <cstdint>
#include <memory>
#include <string>
#include <variant>
#include <vector>

namespace vgyro {

// The kinds of input, one plain struct each; RateProfile validates them.
namespace rate {

struct Constant {
    double rateDps = 0.0;
};

// offsetDps + amplitudeDps * sin(2 pi f t + phaseRad).
struct Sine {
    double amplitudeDps = 0.0;
    double frequencyHz = 0.0;
    double phaseRad = 0.0;
    double offsetDps = 0.0;
};

// A turntable swinging with angle -A cos(2 pi f t): its rate is A 2 pi f sin(2 pi f t).
struct Swing {
    double angleAmplitudeDeg = 0.0;
    double frequencyHz = 0.0;

    double rateAmplitudeDps() const;
};

// rateBeforeDps for t < stepTimeS, rateAfterDps from stepTimeS on.
struct Step {
    double rateBeforeDps = 0.0;
    double rateAfterDps = 0.0;
    double stepTimeS = 0.0;
};

// startRateDps until startTimeS, then rising by slopeDpsPerS.
struct Ramp {
    double startRateDps = 0.0;
    double slopeDpsPerS = 0.0;
    double startTimeS = 0.0;
};

// Linear chirp from t = 0: phase 2 pi (f0 t + (f1 - f0) t^2 / (2 D)) for 0 <= t <= D; the
// frequency is f0 before 0 and held at f1 after D, with a continuous phase.
struct Chirp {
    double amplitudeDps = 0.0;
    double startFrequencyHz = 0.0;
    double endFrequencyHz = 0.0;
    double sweepDurationS = 0.0;
};

// User table, linearly interpolated and held at its first and last value outside.
struct Table {
    std::vector<double> timesS;
    std::vector<double> ratesDps;
};

// The direct model's own assumption: the rate is a random walk of density
// sigma_omega = qOmegaDegH / 3600 (deg/s)/sqrt(s) (docs/model.md). From startRateDps at t = 0,
// omega(k dt) = omega((k-1) dt) + sigma_omega sqrt(dt) z_k with z_k the seeded
// NormalGenerator's variates, linear in between, held at the start before 0. With dt the
// sample period the samples are the exact discrete random walk.
struct RandomWalk {
    double qOmegaDegH = 0.0;
    double stepS = 0.0;
    std::uint64_t seed = 0;
    double startRateDps = 0.0;
};

} // namespace rate

namespace detail {
class RandomWalkPath;
}

class RateProfile {
public:
    using Kind = std::variant<rate::Constant, rate::Sine, rate::Swing, rate::Step, rate::Ramp,
                              rate::Chirp, rate::Table, rate::RandomWalk>;

    // Throws std::invalid_argument when a parameter is not finite, a frequency, duration,
    // random-walk step or q_omega is not > 0, or a table is empty, of unequal lengths or not
    // strictly increasing in time.
    explicit RateProfile(Kind kind);

    static RateProfile constant(double rateDps);
    static RateProfile sine(double amplitudeDps, double frequencyHz, double phaseRad = 0.0,
                            double offsetDps = 0.0);
    static RateProfile swingFromAngle(double angleAmplitudeDeg, double frequencyHz);
    static RateProfile swingFromRate(double rateAmplitudeDps, double frequencyHz);
    static RateProfile step(double rateBeforeDps, double rateAfterDps, double stepTimeS);
    static RateProfile ramp(double startRateDps, double slopeDpsPerS, double startTimeS);
    static RateProfile chirp(double amplitudeDps, double startFrequencyHz, double endFrequencyHz,
                             double sweepDurationS);
    static RateProfile table(std::vector<double> timesS, std::vector<double> ratesDps);
    static RateProfile randomWalk(double qOmegaDegH, double stepS, std::uint64_t seed,
                                  double startRateDps = 0.0);

    double rateDps(double timeS) const;
    // Human-readable text with units, e.g. "sine 50 deg/s, 0.159155 Hz".
    std::string describe() const;
    const Kind& kind() const { return kind_; }

private:
    Kind kind_;
    // A random walk's values, drawn as far as asked for; shared by copies (the same walk).
    std::shared_ptr<detail::RandomWalkPath> walk_;
};

} // namespace vgyro
