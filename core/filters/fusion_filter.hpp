#pragma once
// An incremental fusion filter: blocks of N gyro samples in, fused rate estimates out.
// One code path serves a whole recording and a live stream.

#include <Eigen/Core>
#include <string>

namespace vgyro {

class FusionFilter {
public:
    virtual ~FusionFilter() = default;
    // ratesDps: N x K block (one column per sample); estimateDps receives K fused rates.
    virtual void process(const Eigen::Ref<const Eigen::MatrixXd>& ratesDps,
                         Eigen::Ref<Eigen::VectorXd> estimateDps) = 0;
    // Back to the initial state, as if no sample had been seen.
    virtual void reset() = 0;
    virtual int gyroCount() const = 0;
    // True once the gain has converged and the steady-state form runs.
    virtual bool isSteady() const = 0;
    // Samples processed since the last reset.
    virtual long long sampleCount() const = 0;
    // Sample index at which the steady-state form took over, or -1.
    virtual long long steadySinceSample() const = 0;
};

// The checks every filter makes on a block: throws std::invalid_argument, naming the model,
// unless ratesDps has gyroCount rows and estimateCount == its column count.
void checkFusionBlock(const std::string& modelName, int gyroCount,
                      const Eigen::Ref<const Eigen::MatrixXd>& ratesDps,
                      Eigen::Index estimateCount);

} // namespace vgyro
