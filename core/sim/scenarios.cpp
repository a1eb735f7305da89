#include "core/sim/scenarios.hpp"

#include <numbers>
#include <stdexcept>

namespace vgyro {
namespace {

constexpr int kPaperGyroCount = 6;

// Chosen to resemble the paper's ADXRS300 turntable data (Tables 4-5: 1-sigma of one gyro
// about 1.46 deg/s at 200 Hz), not taken from a datasheet.
namespace adxrs300_like {
constexpr double kArwDegPerSqrtHour = 6.2; // 0.103 (deg/s)/sqrt(Hz) -> 1.46 deg/s at 200 Hz
constexpr double kRrwDegPerHourPerSqrtHour = 100.0;
// Fixed turn-on biases, spread over +-0.3 deg/s with zero mean, so the individual gyros'
// means differ as on real hardware; gyro 1 sits 0.1 deg/s above the array mean as the
// individual gyro of Table 4 does (40.2457 against the fused 40.1457 deg/s).
Eigen::VectorXd initialBiasDps() {
    Eigen::VectorXd bias(kPaperGyroCount);
    bias << 0.10, -0.30, 0.25, -0.15, 0.30, -0.20;
    return bias;
}
} // namespace adxrs300_like

// A scenario without its seed; the array is kPaperGyroCount identical gyros.
struct Preset {
    std::string name;
    std::string description;
    double fsHz;
    double arwDegPerSqrtHour;
    double rrwDegPerHourPerSqrtHour;
    RateProfile input;
    double durationS;
    Eigen::VectorXd initialBiasDps;
    std::vector<double> qOmegaValues;
};

// The mixed record for the adaptive model: still, swinging, still, then a held rate, 30 s each.
// The swing lasts a whole number of half periods, so the rate is continuous at both its ends;
// the held rate is a step (the hardest case for a model that must notice the change).
RateProfile mixedMotion() {
    return RateProfile::segments({0.0, 30.0, 60.0, 90.0},
                                 {RateProfile::constant(0.0),
                                  RateProfile::swingFromAngle(40.0, 0.25),
                                  RateProfile::constant(0.0), RateProfile::constant(40.0)});
}

const std::vector<Preset>& presets() {
    using namespace adxrs300_like;
    static const std::vector<Preset> list = {
        {"table2-constant",
         "Paper Table 2 (simulation): constant 25 deg/s, 6 gyros, ARW 0.0833 deg/sqrt(h), "
         "RRW 600 deg/h/sqrt(h), 100 Hz, 100 s",
         100.0,
         0.0833,
         600.0,
         RateProfile::constant(25.0),
         100.0,
         Eigen::VectorXd(),
         {1e8, 1e4, 1e3, 1e2, 10.0}},
        {"table3-sine",
         "Paper Table 3 (simulation): 50 sin(t) deg/s, 6 gyros, ARW 5 deg/sqrt(h), RRW 6000 "
         "deg/h/sqrt(h), 100 Hz, 100 s",
         100.0,
         5.0,
         6000.0,
         RateProfile::sine(50.0, 1.0 / (2.0 * std::numbers::pi)),
         100.0,
         Eigen::VectorXd(),
         {1e8, 1e4, 1e3, 1e2}},
        {"table4-turntable-constant",
         "Paper Table 4 (turntable): constant 40 deg/s, 6 ADXRS300-like gyros with fixed "
         "biases, 200 Hz, 60 s",
         200.0,
         kArwDegPerSqrtHour,
         kRrwDegPerHourPerSqrtHour,
         RateProfile::constant(40.0),
         60.0,
         initialBiasDps(),
         {1e8, 1e6, 1e4, 1e3, 1e2}},
        {"table5-turntable-swing",
         "Paper Table 5 (turntable): swing 40 deg at 0.25 Hz = 62.8 sin(1.57 t) deg/s, 6 "
         "ADXRS300-like gyros with fixed biases, 200 Hz, 60 s",
         200.0,
         kArwDegPerSqrtHour,
         kRrwDegPerHourPerSqrtHour,
         RateProfile::swingFromAngle(40.0, 0.25),
         60.0,
         initialBiasDps(),
         {1e10, 1e8, 1e6, 1e5, 1e4, 1e3}},
        {"static",
         "Static 0 deg/s, 6 ADXRS300-like gyros, 100 Hz, 1800 s (for the Allan deviation and "
         "noise identification)",
         100.0,
         kArwDegPerSqrtHour,
         kRrwDegPerHourPerSqrtHour,
         RateProfile::constant(0.0),
         1800.0,
         Eigen::VectorXd(),
         {}},
        {"mixed",
         "Mixed motion for the adaptive model: still 0-30 s, swing 40 deg at 0.25 Hz (62.8 "
         "deg/s) 30-60 s, still 60-90 s, held 40 deg/s 90-120 s; 6 ADXRS300-like gyros with "
         "fixed biases, 200 Hz",
         200.0,
         kArwDegPerSqrtHour,
         kRrwDegPerHourPerSqrtHour,
         mixedMotion(),
         120.0,
         initialBiasDps(),
         {}},
    };
    return list;
}

} // namespace

std::vector<std::string> scenarioNames() {
    std::vector<std::string> names;
    for (const Preset& p : presets()) {
        names.push_back(p.name);
    }
    return names;
}

Scenario scenario(const std::string& name, std::uint64_t seed) {
    for (const Preset& p : presets()) {
        if (p.name == name) {
            return Scenario{p.name, p.description,
                            SimulationSpec{GyroArrayModel::identical(kPaperGyroCount, p.fsHz,
                                                                     p.arwDegPerSqrtHour,
                                                                     p.rrwDegPerHourPerSqrtHour),
                                           p.input, p.durationS, seed, p.initialBiasDps},
                            p.qOmegaValues};
        }
    }
    std::string valid;
    for (const std::string& known : scenarioNames()) {
        valid += (valid.empty() ? "" : ", ") + known;
    }
    throw std::invalid_argument("unknown scenario \"" + name + "\"; valid names: " + valid);
}

} // namespace vgyro
