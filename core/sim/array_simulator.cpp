#include "core/sim/array_simulator.hpp"

#include "core/model/units.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace vgyro {
namespace {

// Plain scalar Cholesky with a fixed summation order: Eigen's LLT may vectorise differently
// per instruction set, and the simulator must give the same bits everywhere.
Eigen::MatrixXd lowerCholesky(const Eigen::MatrixXd& covariance) {
    const Eigen::Index n = covariance.rows();
    Eigen::MatrixXd factor = Eigen::MatrixXd::Zero(n, n);
    for (Eigen::Index j = 0; j < n; ++j) {
        double diagonal = covariance(j, j);
        for (Eigen::Index m = 0; m < j; ++m) {
            diagonal -= factor(j, m) * factor(j, m);
        }
        if (!(diagonal > 0.0)) {
            throw std::invalid_argument("ARW covariance is not positive definite");
        }
        factor(j, j) = std::sqrt(diagonal);
        for (Eigen::Index i = j + 1; i < n; ++i) {
            double offDiagonal = covariance(i, j);
            for (Eigen::Index m = 0; m < j; ++m) {
                offDiagonal -= factor(i, m) * factor(j, m);
            }
            factor(i, j) = offDiagonal / factor(j, j);
        }
    }
    return factor;
}

// "6.2 deg/sqrt(h) each" when all gyros agree, "[1, 3, 10] deg/sqrt(h)" otherwise.
void writeValues(std::ostream& out, const std::vector<double>& values, const char* unit) {
    bool allEqual = true;
    for (double v : values) {
        allEqual = allEqual && v == values.front();
    }
    if (allEqual) {
        out << values.front() << ' ' << unit << " each";
        return;
    }
    out << '[';
    for (std::size_t i = 0; i < values.size(); ++i) {
        out << (i > 0 ? ", " : "") << values[i];
    }
    out << "] " << unit;
}

std::string describeSimulation(const GyroArrayModel& array, const RateProfile& input,
                               std::uint64_t seed, const Eigen::VectorXd& initialBiasDps) {
    std::vector<double> arw;
    std::vector<double> rrw;
    for (const GyroNoise& g : array.gyros()) {
        arw.push_back(units::arwToDegPerSqrtHour(g.arwDpsPerSqrtHz));
        rrw.push_back(units::rrwToDegPerHourPerSqrtHour(g.rrwDpsPerSqrtS));
    }
    std::ostringstream out;
    out << "vgyro simulator (paper eq. 1): " << array.gyroCount() << " gyros at " << array.fsHz()
        << " Hz; input " << input.describe() << "; ARW ";
    writeValues(out, arw, "deg/sqrt(h)");
    out << "; RRW ";
    writeValues(out, rrw, "deg/h/sqrt(h)");
    if (array.hasCorrelation()) {
        const Eigen::MatrixXd correlation = array.arwCorrelation();
        out << "; ARW correlation [";
        for (Eigen::Index i = 0; i < correlation.rows(); ++i) {
            for (Eigen::Index j = 0; j < correlation.cols(); ++j) {
                out << (j > 0 ? " " : (i > 0 ? "; " : "")) << correlation(i, j);
            }
        }
        out << ']';
    } else {
        out << "; ARW uncorrelated";
    }
    out << "; initial bias ";
    writeValues(out, std::vector<double>(initialBiasDps.begin(), initialBiasDps.end()), "deg/s");
    out << "; seed " << seed << " (mt19937_64, Marsaglia polar)";
    return out.str();
}

Eigen::VectorXd checkedInitialBias(const Eigen::VectorXd& initialBiasDps, int gyroCount) {
    if (initialBiasDps.size() == 0) {
        return Eigen::VectorXd::Zero(gyroCount);
    }
    if (initialBiasDps.size() != gyroCount) {
        throw std::invalid_argument("initial bias has " + std::to_string(initialBiasDps.size()) +
                                    " entries for " + std::to_string(gyroCount) +
                                    " gyros (give N values or none)");
    }
    if (!initialBiasDps.allFinite()) {
        throw std::invalid_argument("initial bias contains NaN or infinite values");
    }
    return initialBiasDps;
}

} // namespace

ArraySimulator::ArraySimulator(const GyroArrayModel& array, RateProfile input, std::uint64_t seed,
                               const Eigen::VectorXd& initialBiasDps)
    : input_(std::move(input))
    , fsHz_(array.fsHz())
    , whiteNoiseFactor_(lowerCholesky(array.measurementCovariancePerSample()))
    , biasStepStdDps_(array.biasPsd().cwiseSqrt() * std::sqrt(array.samplePeriodS()))
    , biasDps_(checkedInitialBias(initialBiasDps, array.gyroCount()))
    , normal_(seed)
    , description_(describeSimulation(array, input_, seed, biasDps_)) {}

Recording ArraySimulator::nextBlock(Eigen::Index sampleCount) {
    if (sampleCount < 1) {
        throw std::invalid_argument("a simulated block needs at least 1 sample");
    }
    const Eigen::Index n = biasDps_.size();
    Recording block;
    block.fsHz = fsHz_;
    block.timeS = TimeAxis::uniform(sampleCount, fsHz_, static_cast<double>(nextSampleIndex_));
    block.ratesDps.resize(n, sampleCount);
    block.referenceDps = Eigen::VectorXd(sampleCount);
    block.channelNames = Recording::defaultChannelNames(static_cast<int>(n));
    block.provenance = description_;

    Eigen::VectorXd z(n);
    for (Eigen::Index k = 0; k < sampleCount; ++k) {
        const double omegaDps = input_.rateDps(block.timeS(k));
        (*block.referenceDps)(k) = omegaDps;
        for (Eigen::Index i = 0; i < n; ++i) {
            z(i) = normal_.next();
        }
        for (Eigen::Index i = 0; i < n; ++i) {
            double noiseDps = 0.0;
            for (Eigen::Index m = 0; m <= i; ++m) {
                noiseDps += whiteNoiseFactor_(i, m) * z(m);
            }
            block.ratesDps(i, k) = omegaDps + biasDps_(i) + noiseDps;
        }
        for (Eigen::Index i = 0; i < n; ++i) {
            biasDps_(i) += biasStepStdDps_(i) * normal_.next();
        }
    }
    nextSampleIndex_ += sampleCount;
    return block;
}

Recording simulateArray(const SimulationSpec& spec) {
    if (!(spec.durationS > 0.0) || !std::isfinite(spec.durationS)) {
        throw std::invalid_argument("simulation duration must be finite and > 0 s");
    }
    const double samples = std::round(spec.durationS * spec.array.fsHz());
    // The upper limit keeps the sample count a valid index long before memory runs out.
    constexpr double kMaxSamples = 1e10;
    if (samples < 2.0 || samples > kMaxSamples) {
        std::ostringstream msg;
        msg << "simulation of " << spec.durationS << " s at " << spec.array.fsHz() << " Hz gives "
            << samples << " samples; it needs 2 .. " << kMaxSamples;
        throw std::invalid_argument(msg.str());
    }
    ArraySimulator simulator(spec.array, spec.input, spec.seed, spec.initialBiasDps);
    Recording recording = simulator.nextBlock(static_cast<Eigen::Index>(samples));
    std::ostringstream provenance;
    provenance << simulator.description() << "; duration " << spec.durationS << " s";
    recording.provenance = provenance.str();
    return recording;
}

} // namespace vgyro
