#include "core/filters/covariance_blocks.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace vgyro::detail {

namespace {

// Union-find with path halving: the root of state i's group.
std::size_t findRoot(std::vector<std::size_t>& parent, std::size_t i) {
    while (parent[i] != i) {
        parent[i] = parent[parent[i]];
        i = parent[i];
    }
    return i;
}

bool coupled(const Eigen::Ref<const Eigen::MatrixXd>& a, Eigen::Index i, Eigen::Index j,
             double relativeTolerance) {
    return std::abs(a(i, j)) > relativeTolerance * std::sqrt(std::abs(a(i, i) * a(j, j)));
}

} // namespace

std::vector<std::vector<int>> uncoupledStateGroups(const Eigen::Ref<const Eigen::MatrixXd>& process,
                                                   const Eigen::Ref<const Eigen::MatrixXd>& initial,
                                                   double relativeTolerance) {
    const auto n = static_cast<std::size_t>(process.rows());
    std::vector<std::size_t> parent(n);
    std::iota(parent.begin(), parent.end(), std::size_t{0});
    for (std::size_t c = 0; c < n; ++c) {
        for (std::size_t r = c + 1; r < n; ++r) {
            const auto row = static_cast<Eigen::Index>(r);
            const auto column = static_cast<Eigen::Index>(c);
            if (coupled(process, row, column, relativeTolerance) ||
                coupled(initial, row, column, relativeTolerance)) {
                parent[findRoot(parent, r)] = findRoot(parent, c);
            }
        }
    }
    std::vector<std::vector<int>> groups;
    std::vector<std::size_t> groupOfRoot(n, n); // n: no group yet
    for (std::size_t i = 0; i < n; ++i) {
        std::size_t& group = groupOfRoot[findRoot(parent, i)];
        if (group == n) {
            group = groups.size();
            groups.emplace_back();
        }
        groups[group].push_back(static_cast<int>(i));
    }
    return groups;
}

std::optional<CovarianceBlocks>
CovarianceBlocks::find(const Eigen::Ref<const Eigen::MatrixXd>& process,
                       const Eigen::Ref<const Eigen::MatrixXd>& initial,
                       const Eigen::Ref<const Eigen::VectorXd>& outputFromState,
                       const Eigen::Ref<const Eigen::VectorXd>& noiseVariance, int rateState) {
    std::vector<std::vector<int>> groups =
        uncoupledStateGroups(process, initial, kCouplingTolerance);
    std::size_t largest = 0;
    for (const std::vector<int>& group : groups) {
        largest = std::max(largest, group.size());
    }
    if (2 * largest > static_cast<std::size_t>(process.rows())) {
        return std::nullopt;
    }
    // The measured states alone first (stable: each part keeps its order).
    const auto measured = noiseVariance.size();
    const auto scalar = std::stable_partition(groups.begin(), groups.end(), [&](const auto& g) {
        return g.size() == 1 && g[0] < measured && g[0] != rateState;
    });
    const auto scalarCount = static_cast<std::size_t>(scalar - groups.begin());
    return CovarianceBlocks(groups, scalarCount, process, outputFromState, noiseVariance,
                            rateState);
}

template <typename Visit> void CovarianceBlocks::forEachEntry(Visit&& visit) const {
    for (const Block& block : blocks_) {
        for (Eigen::Index c = 0; c < block.size; ++c) {
            const int stateC = stateOrder_[static_cast<std::size_t>(block.stateOffset + c)];
            for (Eigen::Index r = 0; r < block.size; ++r) {
                const int stateR = stateOrder_[static_cast<std::size_t>(block.stateOffset + r)];
                visit(stateR, stateC,
                      static_cast<std::size_t>(block.covarianceOffset + c * block.size + r));
            }
        }
    }
}

CovarianceBlocks::CovarianceBlocks(const std::vector<std::vector<int>>& groups,
                                   std::size_t scalarCount,
                                   const Eigen::Ref<const Eigen::MatrixXd>& process,
                                   const Eigen::Ref<const Eigen::VectorXd>& outputFromState,
                                   const Eigen::Ref<const Eigen::VectorXd>& noiseVariance,
                                   int rateState)
    : noiseVariance_(noiseVariance.begin(), noiseVariance.end())
    , rateState_(rateState)
    , innovations_(static_cast<std::size_t>(noiseVariance.size()), ScalarInnovation{1.0, 0.0}) {
    for (std::size_t g = 0; g < scalarCount; ++g) {
        const int state = groups[g][0];
        scalarStates_.push_back(state);
        scalarNoise_.push_back(noiseVariance(state));
    }
    scalarZ_.resize(scalarCount);
    for (int j = 0; j < static_cast<int>(noiseVariance.size()); ++j) {
        if (std::find(scalarStates_.begin(), scalarStates_.end(), j) == scalarStates_.end()) {
            otherMeasured_.push_back(j);
        }
    }
    const auto n = static_cast<std::size_t>(process.rows());
    blockOfState_.resize(n);
    indexInBlock_.resize(n);
    Eigen::Index covarianceOffset = 0;
    Eigen::Index largest = 0;
    for (const std::vector<int>& group : groups) {
        const auto size = static_cast<Eigen::Index>(group.size());
        for (std::size_t i = 0; i < group.size(); ++i) {
            blockOfState_[static_cast<std::size_t>(group[i])] = static_cast<int>(blocks_.size());
            indexInBlock_[static_cast<std::size_t>(group[i])] = static_cast<int>(i);
        }
        blocks_.push_back({covarianceOffset, static_cast<Eigen::Index>(stateOrder_.size()), size});
        stateOrder_.insert(stateOrder_.end(), group.begin(), group.end());
        covarianceOffset += size * size;
        largest = std::max(largest, size);
    }
    covariance_.assign(static_cast<std::size_t>(covarianceOffset), 0.0);
    process_.assign(static_cast<std::size_t>(covarianceOffset), 0.0);
    state_.assign(n, 0.0);
    output_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        output_[i] = outputFromState(stateOrder_[i]);
    }
    forEachEntry([&](int r, int c, std::size_t entry) { process_[entry] = process(r, c); });
    scratchA_.resize(static_cast<std::size_t>(largest));
    scratchK_.resize(static_cast<std::size_t>(largest));
    scratchU_.resize(static_cast<std::size_t>(largest));
    for (const int j : otherMeasured_) {
        const auto block = static_cast<std::size_t>(blockOfState_[static_cast<std::size_t>(j)]);
        const auto measuredInBlock =
            std::count_if(stateOrder_.begin() + blocks_[block].stateOffset,
                          stateOrder_.begin() + blocks_[block].stateOffset + blocks_[block].size,
                          [&](int state) { return state < noiseVariance.size(); });
        std::optional<SettledGain>& settled = settled_.emplace_back();
        if (measuredInBlock == 1) {
            const auto size = static_cast<std::size_t>(blocks_[block].size);
            settled.emplace();
            settled->block = static_cast<int>(block);
            settled->local = indexInBlock_[static_cast<std::size_t>(j)];
            settled->rateIncrement = j == rateState;
            settled->column.resize(size);
            settled->gain.resize(size);
            settled->rank2Term.resize(size * size);
            settled->rank1Term.resize(size * size);
        }
    }
}

void CovarianceBlocks::noteUpdate(SettledGain& settled, double q, double r) {
    const Block& block = blocks_[static_cast<std::size_t>(settled.block)];
    const double* p = covariance_.data() + block.covarianceOffset;
    const auto n = static_cast<std::size_t>(block.size);
    const auto local = static_cast<std::size_t>(settled.local);
    const double* column = p + local * n;
    const bool same = settled.columnKnown && std::equal(column, column + n, settled.column.begin());
    std::copy(column, column + n, settled.column.begin());
    settled.columnKnown = true;
    settled.settled = same;
    if (!same) {
        return;
    }
    // The scratch holds this update's terms: a = P e_j (the prior column), k, and u, or for the
    // rate increment sqrt(q) m in u's place, u then again from a and k as the update made it.
    const double* a = scratchA_.data();
    const double* k = scratchK_.data();
    std::vector<double> u(n);
    const double s0 = a[local] + r;
    for (std::size_t i = 0; i < n; ++i) {
        u[i] = settled.rateIncrement ? 0.5 * s0 * k[i] - a[i] : scratchU_[i];
    }
    const double* m = scratchU_.data();
    for (std::size_t c = 0; c < n; ++c) {
        for (std::size_t row = 0; row < n; ++row) {
            settled.rank2Term[c * n + row] = u[c] * k[row] + k[c] * u[row];
            settled.rank1Term[c * n + row] = m[c] * m[row];
        }
    }
    std::copy(k, k + n, settled.gain.begin());
    const double s = settled.rateIncrement ? s0 + q : s0;
    settled.variance = s;
    settled.inverseVariance = 1.0 / s;
    settled.q = q;
}

int CovarianceBlocks::settledBlockCount() const {
    return static_cast<int>(std::count_if(settled_.begin(), settled_.end(),
                                          [](const auto& s) { return s && s->settled; }));
}

void CovarianceBlocks::assign(const Eigen::Ref<const Eigen::MatrixXd>& covariance,
                              const Eigen::Ref<const Eigen::VectorXd>& state) {
    forEachEntry([&](int r, int c, std::size_t entry) { covariance_[entry] = covariance(r, c); });
    lastGain_.assign(covariance_.size(), 0.0);
    for (std::optional<SettledGain>& settled : settled_) {
        if (settled) {
            settled->settled = false;
            settled->columnKnown = false;
        }
    }
    assignState(state);
}

void CovarianceBlocks::assignState(const Eigen::Ref<const Eigen::VectorXd>& state) {
    for (std::size_t i = 0; i < stateOrder_.size(); ++i) {
        state_[i] = state(stateOrder_[i]);
    }
}

void CovarianceBlocks::copyCovarianceTo(Eigen::Ref<Eigen::MatrixXd> covariance) const {
    covariance.setZero();
    forEachEntry([&](int r, int c, std::size_t entry) { covariance(r, c) = covariance_[entry]; });
}

void CovarianceBlocks::copyStateTo(Eigen::Ref<Eigen::VectorXd> state) const {
    for (std::size_t i = 0; i < stateOrder_.size(); ++i) {
        state(stateOrder_[i]) = state_[i];
    }
}

GainSummary CovarianceBlocks::gainSummary(const Eigen::Ref<const Eigen::VectorXd>& noiseVariance) {
    const Eigen::VectorXd inverseVariance = noiseVariance.cwiseInverse();
    const Eigen::Index measured = noiseVariance.size();
    GainSummary summary{0.0, 0.0, 0.0};
    forEachEntry([&](int /*row*/, int column, std::size_t entry) {
        summary.largestCovariance =
            std::max(summary.largestCovariance, std::abs(covariance_[entry]));
        if (column < measured) {
            const double gain = covariance_[entry] * inverseVariance(column);
            summary.largestGain = std::max(summary.largestGain, std::abs(gain));
            summary.largestChange =
                std::max(summary.largestChange, std::abs(gain - lastGain_[entry]));
            lastGain_[entry] = gain;
        }
    });
    return summary;
}

} // namespace vgyro::detail
