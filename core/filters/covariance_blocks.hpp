#pragma once
// The time-varying filter's covariance and state as independent diagonal blocks, when the
// model has them. Each scalar measurement sees one state, so its update changes only the rows
// and columns of the block that holds that state: if the process and initial covariances are
// block-diagonal, P stays so exactly, and a sample costs the sum of the measured blocks'
// squared sizes instead of S^2 per measurement. For N identical gyros in the direct model the
// blocks are the N-1 whitened differences (1 x 1 each) and the common mode with the mean bias
// (2 x 2): O(N) per sample instead of O(N^3).

#include "core/filters/scalar_joseph_update.hpp"

#include <Eigen/Core>
#include <optional>
#include <type_traits>
#include <vector>

namespace vgyro::detail {

// Couplings |A_ij| <= kCouplingTolerance sqrt(A_ii A_jj) of the process or initial covariance
// count as none: whitening identical gyros leaves correlations of about 1e-16 where theory has
// 0 (measured: 2e-16 for 6 gyros, 2e-15 for 256, 1.1e-14 for 256 with correlated noise), and
// dropping them moved the estimates by at most 4e-14 relative in covariance_blocks_test.
inline constexpr double kCouplingTolerance = 1e-13;

// The states in groups that neither covariance couples, directly or through other states
// (connected components); each group ascending, groups ordered by their first state.
std::vector<std::vector<int>> uncoupledStateGroups(const Eigen::Ref<const Eigen::MatrixXd>& process,
                                                   const Eigen::Ref<const Eigen::MatrixXd>& initial,
                                                   double relativeTolerance);

// What the engine's steady-state check needs of the gain K = P H^T R^-1 (H = [I_M 0]) and of P.
struct GainSummary {
    double largestGain;       // max |K_ij|
    double largestChange;     // max |K_ij - K_ij at the previous check| (0 before the first)
    double largestCovariance; // max |P_ij|
};

class CovarianceBlocks {
public:
    // The blocks of the model, or none when they would not pay: when the largest block holds
    // more than half the states, the dense fixed-size filter is as fast.
    // noiseVariance: var(v_j) of the measurements z_j = x_j + v_j, j < M; rateState: the state
    // whose update absorbs the rate increment (-1: none).
    static std::optional<CovarianceBlocks>
    find(const Eigen::Ref<const Eigen::MatrixXd>& process,
         const Eigen::Ref<const Eigen::MatrixXd>& initial,
         const Eigen::Ref<const Eigen::VectorXd>& outputFromState,
         const Eigen::Ref<const Eigen::VectorXd>& noiseVariance, int rateState);

    // A new start from the dense covariance (its off-block entries are dropped) and state; the
    // previous gain is 0 again.
    void assign(const Eigen::Ref<const Eigen::MatrixXd>& covariance,
                const Eigen::Ref<const Eigen::VectorXd>& state);
    void assignState(const Eigen::Ref<const Eigen::VectorXd>& state);

    // Predict: P += Q.
    void addProcessCovariance();
    // Every measurement's update (scalar_joseph_update.hpp) on its block, for z = T y;
    // q the rate increment variance and sqrtQ its root. The measured states that are blocks of
    // their own go first, in one loop over contiguous entries (for identical gyros all but one:
    // their divisions overlap); the blocks are independent, so the order does not change a bit.
    // A block with one measured state whose gain has settled (SettledGain) repeats its last
    // update's terms instead of computing them again: the same bits.
    void updateAll(const double* z, double q, double sqrtQ);
    // Measurement j's innovation in the last updateAll, for the likelihood.
    ScalarInnovation innovation(Eigen::Index j) const {
        return innovations_[static_cast<std::size_t>(j)];
    }
    // outputFromState^T x.
    double output() const;
    // The summary of K and P from the blocks alone (K and P are 0 off them), and K kept for the
    // next call's change. noiseVariance: R's diagonal, M entries for the states 0 .. M-1.
    GainSummary gainSummary(const Eigen::Ref<const Eigen::VectorXd>& noiseVariance);

    // The dense forms, in the model's state order.
    void copyCovarianceTo(Eigen::Ref<Eigen::MatrixXd> covariance) const;
    void copyStateTo(Eigen::Ref<Eigen::VectorXd> state) const;
    int blockCount() const { return static_cast<int>(blocks_.size()); }
    // How many blocks run on a settled gain now.
    int settledBlockCount() const;

private:
    struct Block {
        Eigen::Index covarianceOffset; // first entry of its column-major P in covariance_
        Eigen::Index stateOffset;      // first of its states in state_
        Eigen::Index size;
    };
    // groups: the first scalarCount of them are the measured states alone.
    CovarianceBlocks(const std::vector<std::vector<int>>& groups, std::size_t scalarCount,
                     const Eigen::Ref<const Eigen::MatrixXd>& process,
                     const Eigen::Ref<const Eigen::VectorXd>& outputFromState,
                     const Eigen::Ref<const Eigen::VectorXd>& noiseVariance, int rateState);
    ScalarInnovation update(int j, double z, double r);
    ScalarInnovation updateWithRateIncrement(int j, double z, double r, double q, double sqrtQ);
    // visit(state r, state c, index in covariance_) for every entry of every block.
    template <typename Visit> void forEachEntry(Visit&& visit) const;
    // update(size, P, x, n, index of j) on the block of state j, with the size fixed at
    // compile time where blocks usually are (1 x 1 and 2 x 2).
    template <typename Update> ScalarInnovation onBlockOf(int j, Update&& update);
    UpdateScratch scratch() { return {scratchA_.data(), scratchK_.data(), scratchU_.data()}; }

    // The update of a block with one measured state reads P only in that state's column (and row,
    // the same numbers): its gain k, the u of the rank-2 term and the m of the rate increment's
    // rank-1 term (scalar_joseph_update.hpp) are functions of that column, q and var(v). When an
    // update leaves the column bitwise as the previous one did, every later update at the same q
    // computes the same k, u and m again, and the column stays as it is: the gain has settled in
    // floating point. The block then keeps the column, adds the same terms to its other entries
    // (Q, then u k^T + k u^T, then q m m^T, each as the update adds it) and updates x with k,
    // which gives the bits of the full update without its chain of dependent operations (the
    // direct model's common mode and mean bias: 6 gyros at 200 Hz, q_omega = 1e4, settle after
    // 150 samples, the time-varying filter runs until about 300,000). Another q brings the full
    // update back.
    struct SettledGain {
        int block = 0; // in blocks_
        int local = 0; // the measured state, in the block
        bool rateIncrement = false;
        bool settled = false;
        bool columnKnown = false;
        double q = 0.0;        // the rate increment variance it settled at
        double variance = 0.0; // s of the innovation
        double inverseVariance = 0.0;
        std::vector<double> column;    // the measured column after the last update
        std::vector<double> gain;      // k
        std::vector<double> rank2Term; // per entry of the block (column-major)
        std::vector<double> rank1Term; // the same, with a rate increment
    };
    // After the full update of settled.block: settles when the column came out as before.
    void noteUpdate(SettledGain& settled, double q, double r);
    ScalarInnovation settledUpdate(const SettledGain& settled, double z);

    std::vector<Block> blocks_;
    std::vector<int> stateOrder_;    // the states, block by block
    std::vector<int> blockOfState_;  // per model state
    std::vector<int> indexInBlock_;  // per model state
    std::vector<double> covariance_; // the blocks' P, one after the other
    std::vector<double> process_;    // Q in the same layout
    std::vector<double> state_;      // x in stateOrder_
    std::vector<double> output_;     // outputFromState in stateOrder_
    std::vector<double> lastGain_;   // K at the previous gainSummary, laid out like covariance_
    // The measured states alone, first in the layout: their states, var(v) and z.
    std::vector<int> scalarStates_;
    std::vector<double> scalarNoise_;
    std::vector<double> scalarZ_;
    std::vector<int> otherMeasured_;                  // the other measured states, ascending
    std::vector<std::optional<SettledGain>> settled_; // per otherMeasured_: one measured state
    std::vector<double> noiseVariance_;
    int rateState_;
    std::vector<ScalarInnovation> innovations_; // per measurement
    std::vector<double> scratchA_, scratchK_, scratchU_;
};

// Inline: these run per sample, inside the engine's widened loop.

template <typename Update> ScalarInnovation CovarianceBlocks::onBlockOf(int j, Update&& update) {
    const auto state = static_cast<std::size_t>(j);
    const Block& block = blocks_[static_cast<std::size_t>(blockOfState_[state])];
    double* p = covariance_.data() + block.covarianceOffset;
    double* x = state_.data() + block.stateOffset;
    const int local = indexInBlock_[state];
    switch (block.size) {
    case 1:
        return update(std::integral_constant<int, 1>{}, p, x, block.size, local);
    case 2:
        return update(std::integral_constant<int, 2>{}, p, x, block.size, local);
    default:
        return update(std::integral_constant<int, Eigen::Dynamic>{}, p, x, block.size, local);
    }
}

inline ScalarInnovation CovarianceBlocks::update(int j, double z, double r) {
    return onBlockOf(j, [&](auto size, double* p, double* x, Eigen::Index n, int local) {
        return josephUpdate<decltype(size)::value>(p, x, n, local, z, r, scratch());
    });
}

inline ScalarInnovation CovarianceBlocks::updateWithRateIncrement(int j, double z, double r,
                                                                  double q, double sqrtQ) {
    return onBlockOf(j, [&](auto size, double* p, double* x, Eigen::Index n, int local) {
        return josephUpdateWithRateIncrement<decltype(size)::value>(p, x, n, local, z, r, q, sqrtQ,
                                                                    scratch());
    });
}

inline void CovarianceBlocks::updateAll(const double* z, double q, double sqrtQ) {
    const std::size_t scalars = scalarStates_.size();
    for (std::size_t i = 0; i < scalars; ++i) {
        scalarZ_[i] = z[static_cast<std::size_t>(scalarStates_[i])];
    }
    // josephUpdate<1> on each, written out so the loop runs over contiguous arrays: the same
    // operations in the same order, so the same bits.
    double* __restrict p = covariance_.data();
    double* __restrict x = state_.data();
    const double* __restrict r = scalarNoise_.data();
    const double* __restrict zs = scalarZ_.data();
    for (std::size_t i = 0; i < scalars; ++i) {
        const double a = p[i];
        const double s = a + r[i];
        const double sInverse = 1.0 / s;
        const double k = a * sInverse;
        const double innovation = zs[i] - x[i];
        x[i] += k * innovation;
        const double u = 0.5 * s * k - a;
        p[i] += u * k + k * u;
        innovations_[static_cast<std::size_t>(scalarStates_[i])] = {s, innovation * innovation *
                                                                           sInverse};
    }
    for (std::size_t o = 0; o < otherMeasured_.size(); ++o) {
        const int j = otherMeasured_[o];
        const auto m = static_cast<std::size_t>(j);
        std::optional<SettledGain>& settled = settled_[o];
        if (settled && settled->settled && (!settled->rateIncrement || q == settled->q)) {
            innovations_[m] = settledUpdate(*settled, z[m]);
            continue;
        }
        innovations_[m] = j == rateState_
                              ? updateWithRateIncrement(j, z[m], noiseVariance_[m], q, sqrtQ)
                              : update(j, z[m], noiseVariance_[m]);
        if (settled) {
            noteUpdate(*settled, q, noiseVariance_[m]);
        }
    }
}

inline ScalarInnovation CovarianceBlocks::settledUpdate(const SettledGain& settled, double z) {
    const Block& block = blocks_[static_cast<std::size_t>(settled.block)];
    double* __restrict p = covariance_.data() + block.covarianceOffset;
    double* __restrict x = state_.data() + block.stateOffset;
    const Eigen::Index n = block.size;
    const Eigen::Index local = settled.local;
    const double innovation = z - x[local];
    for (Eigen::Index i = 0; i < n; ++i) {
        x[i] += settled.gain[static_cast<std::size_t>(i)] * innovation;
    }
    // P + Q came in (addProcessCovariance): the column goes back to its settled value.
    for (Eigen::Index c = 0; c < n; ++c) {
        for (Eigen::Index r = 0; r < n; ++r) {
            const auto entry = static_cast<std::size_t>(c * n + r);
            if (r == local || c == local) {
                p[entry] = settled.column[static_cast<std::size_t>(r == local ? c : r)];
                continue;
            }
            p[entry] += settled.rank2Term[entry];
            if (settled.rateIncrement) {
                p[entry] += settled.rank1Term[entry];
            }
        }
    }
    return {settled.variance, innovation * innovation * settled.inverseVariance};
}

inline void CovarianceBlocks::addProcessCovariance() {
    double* __restrict p = covariance_.data();
    const double* __restrict q = process_.data();
    const std::size_t n = covariance_.size();
    for (std::size_t i = 0; i < n; ++i) {
        p[i] += q[i];
    }
}

inline double CovarianceBlocks::output() const {
    double sum = 0.0;
    for (std::size_t i = 0; i < state_.size(); ++i) {
        sum += output_[i] * state_[i];
    }
    return sum;
}

} // namespace vgyro::detail
