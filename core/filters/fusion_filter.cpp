#include "core/filters/fusion_filter.hpp"

#include <stdexcept>

namespace vgyro {

void checkFusionBlock(const std::string& modelName, int gyroCount,
                      const Eigen::Ref<const Eigen::MatrixXd>& ratesDps,
                      Eigen::Index estimateCount) {
    if (ratesDps.rows() != gyroCount) {
        throw std::invalid_argument(modelName + " filter: block has " +
                                    std::to_string(ratesDps.rows()) + " channels, the array has " +
                                    std::to_string(gyroCount));
    }
    if (estimateCount != ratesDps.cols()) {
        throw std::invalid_argument(modelName + " filter: output has room for " +
                                    std::to_string(estimateCount) + " samples, the block has " +
                                    std::to_string(ratesDps.cols()));
    }
}

} // namespace vgyro
