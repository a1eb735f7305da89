// Tests of the block-diagonal time-varying filter (core/filters/covariance_blocks.hpp): which
// states the models of identical and of different gyros split into (from theory), and the
// engine on blocks against the same engine on its dense covariance (the filter as it was before
// the blocks, itself tested against a textbook filter in filters_test.cpp): estimates,
// likelihood, state and steady-state switch to 1e-12 relative.

#include "core/filters/covariance_blocks.hpp"
#include "core/filters/differencing_filter.hpp"
#include "core/filters/direct_filter.hpp"
#include "core/filters/kalman_engine.hpp"
#include "core/sim/array_simulator.hpp"
#include "core/sim/rate_profile.hpp"
#include "tests/core/array_spec.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <optional>
#include <string>
#include <vector>

namespace vgyro {
namespace {

using detail::CovarianceLayout;
using detail::makeKalmanEngine;

// The groups theory predicts for the direct model of N identical gyros in the xi coordinates
// of directModel: each whitened difference alone (W W^T = I / r), the common mode with the mean
// bias (both carry c^T b).
std::vector<std::vector<int>> identicalDirectGroups(int n) {
    std::vector<std::vector<int>> groups;
    for (int i = 0; i + 1 < n; ++i) {
        groups.push_back({i});
    }
    groups.push_back({n - 1, n});
    return groups;
}

test::ArraySpec identicalSpec(int n, double arw, double rrw, double rho, double fsHz) {
    return {std::vector<double>(static_cast<std::size_t>(n), arw),
            std::vector<double>(static_cast<std::size_t>(n), rrw), rho, fsHz};
}

std::vector<std::vector<int>> groupsOf(const ScalarMeasurementModel& model) {
    return detail::uncoupledStateGroups(model.processCovariance, model.initialCovariance,
                                        detail::kCouplingTolerance);
}

TEST(UncoupledStateGroups, AreTheConnectedComponentsOfBothCovariances) {
    // 0-2 coupled by Q, 2-4 by P0 only, 1 and 3 alone; a coupling at 1e-15 of
    // sqrt(A_ii A_jj) is below the tolerance, one at 1e-9 is not.
    Eigen::MatrixXd q = Eigen::MatrixXd::Identity(5, 5);
    Eigen::MatrixXd p0 = 4.0 * Eigen::MatrixXd::Identity(5, 5);
    q(0, 2) = q(2, 0) = 0.5;
    p0(2, 4) = p0(4, 2) = 1.0;
    p0(1, 3) = p0(3, 1) = 4e-15;
    EXPECT_EQ(detail::uncoupledStateGroups(q, p0, 1e-13),
              (std::vector<std::vector<int>>{{0, 2, 4}, {1}, {3}}));
    p0(1, 3) = p0(3, 1) = 4e-9;
    EXPECT_EQ(detail::uncoupledStateGroups(q, p0, 1e-13),
              (std::vector<std::vector<int>>{{0, 2, 4}, {1, 3}}));
}

TEST(UncoupledStateGroups, IdenticalGyrosSplitIntoDifferencesAndTheCommonModePair) {
    for (int n : {2, 6, 64, 256}) {
        SCOPED_TRACE(std::to_string(n) + " gyros");
        for (double rho : {0.0, 0.3}) {
            const GyroArrayModel array = identicalSpec(n, 6.0, 300.0, rho, 200.0).model();
            EXPECT_EQ(groupsOf(directModel(array, 1e3, {})), identicalDirectGroups(n));
            // Differencing: the whitened differences and the mean bias, all alone.
            const std::vector<std::vector<int>> groups = groupsOf(differencingModel(array, {}));
            EXPECT_EQ(groups.size(), static_cast<std::size_t>(n));
        }
    }
}

TEST(UncoupledStateGroups, DifferentGyrosCoupleEveryState) {
    const test::ArraySpec different{{3.0, 6.0, 12.0}, {100.0, 600.0, 2000.0}, 0.0, 100.0};
    const test::ArraySpec correlated{
        {5.0, 6.0, 7.0, 8.0}, {400.0, 500.0, 300.0, 800.0}, 0.3, 100.0};
    for (const test::ArraySpec& spec : {different, correlated}) {
        const ScalarMeasurementModel model = directModel(spec.model(), 1e3, {});
        EXPECT_EQ(groupsOf(model).size(), 1U);
        EXPECT_FALSE(makeKalmanEngine(model, true)->hasCovarianceBlocks());
    }
}

struct EngineRun {
    Eigen::VectorXd estimate;
    double innovationCost;
    long long steadySince;
    Eigen::VectorXd state;
    Eigen::MatrixXd covariance;
};

// The engine over the readings with the likelihood, q changed to qLater half-way (which leaves
// the steady state), x0 as the filters start it (the mean of the first sample in the rate).
EngineRun run(const ScalarMeasurementModel& model, const Eigen::MatrixXd& rates, double qLater,
              CovarianceLayout layout, bool expectBlocks) {
    const auto engine = makeKalmanEngine(model, true, layout);
    EXPECT_EQ(engine->hasCovarianceBlocks(), expectBlocks);
    if (model.rateState >= 0) {
        Eigen::VectorXd x0 = Eigen::VectorXd::Zero(model.stateCount());
        x0(model.rateState) = rates.col(0).mean();
        engine->setInitialState(x0);
    }
    const Eigen::Index half = rates.cols() / 2;
    EngineRun result;
    result.estimate.resize(rates.cols());
    engine->processWithLikelihood(rates.leftCols(half), result.estimate.head(half));
    if (model.rateState >= 0) {
        engine->setRateIncrementVariance(qLater);
    }
    engine->processWithLikelihood(rates.rightCols(rates.cols() - half),
                                  result.estimate.tail(rates.cols() - half));
    result.innovationCost = engine->innovationCost();
    result.steadySince = engine->steadySinceSample();
    result.state = engine->state();
    result.covariance = engine->covariance();
    return result;
}

double relativeTo(const Eigen::MatrixXd& a, const Eigen::MatrixXd& reference) {
    return (a - reference).cwiseAbs().maxCoeff() / std::max(1.0, reference.cwiseAbs().maxCoeff());
}

void expectBlocksMatchDense(const ScalarMeasurementModel& model, const Eigen::MatrixXd& rates,
                            double qLater, bool expectSteady) {
    const EngineRun dense = run(model, rates, qLater, CovarianceLayout::Dense, false);
    const EngineRun blocks = run(model, rates, qLater, CovarianceLayout::Automatic, true);
    EXPECT_LT(relativeTo(blocks.estimate, dense.estimate), 1e-12);
    EXPECT_NEAR(blocks.innovationCost, dense.innovationCost,
                1e-12 * std::abs(dense.innovationCost));
    EXPECT_EQ(blocks.steadySince, dense.steadySince);
    EXPECT_EQ(dense.steadySince >= 0, expectSteady);
    EXPECT_LT(relativeTo(blocks.state, dense.state), 1e-12);
    EXPECT_LT(relativeTo(blocks.covariance, dense.covariance), 1e-12);
}

Eigen::MatrixXd simulated(const GyroArrayModel& array, double durationS) {
    Eigen::VectorXd bias(array.gyroCount());
    for (Eigen::Index i = 0; i < bias.size(); ++i) {
        bias(i) = 0.2 * std::sin(1.7 * static_cast<double>(i) + 0.3);
    }
    return simulateArray({array, RateProfile::sine(20.0, 0.3, 0.2, 10.0), durationS, 7, bias})
        .ratesDps;
}

TEST(CovarianceBlocks, MatchTheDenseFilterForIdenticalGyros) {
    // Fast bias modes (RRW 6000), so the gain converges, switches to the steady state, leaves
    // it at the q change and converges again within the run.
    struct Case {
        int n;
        double rho;
        double durationS;
        bool converges;
    };
    for (const Case c :
         {Case{2, 0.0, 400.0, true}, Case{6, 0.0, 400.0, true}, Case{4, 0.3, 400.0, true},
          Case{10, 0.0, 400.0, true}, Case{64, 0.0, 20.0, false}}) {
        const GyroArrayModel array = identicalSpec(c.n, 6.0, 6000.0, c.rho, 100.0).model();
        const Eigen::MatrixXd rates = simulated(array, c.durationS);
        for (double qOmega : {10.0, 1e4, 1e8}) {
            SCOPED_TRACE(std::to_string(c.n) + " gyros, rho " + std::to_string(c.rho) +
                         ", q_omega " + std::to_string(qOmega));
            const ScalarMeasurementModel model = directModel(array, qOmega, {});
            const double qLater = 100.0 * model.rateIncrementVariance;
            expectBlocksMatchDense(model, rates, qLater, c.converges);
        }
        SCOPED_TRACE(std::to_string(c.n) + " gyros, differencing");
        expectBlocksMatchDense(differencingModel(array, {}), rates, 0.0, c.converges);
    }
}

// At run-time sizes the engine transforms the readings of 64 samples by one matrix product; fed
// one sample a call it runs a matrix-vector product per sample, as it did before. Both must
// agree to 1e-12 relative, including the switch to the steady state, on blocks and dense.
TEST(ArrayKalmanEngine, BlockTransformMatchesOneSampleAtATime) {
    std::vector<double> arw;
    std::vector<double> rrw;
    for (int i = 0; i < 12; ++i) {
        arw.push_back(5.0 + 0.25 * i);
        rrw.push_back(4000.0 + 300.0 * i);
    }
    for (const GyroArrayModel& array : {identicalSpec(10, 6.0, 6000.0, 0.0, 100.0).model(),
                                        test::ArraySpec{arw, rrw, 0.0, 100.0}.model()}) {
        SCOPED_TRACE(std::to_string(array.gyroCount()) + " gyros");
        const Eigen::MatrixXd rates = simulated(array, 300.0);
        const ScalarMeasurementModel model = directModel(array, 1e4, {});
        const auto whole = makeKalmanEngine(model, true, CovarianceLayout::Automatic);
        const auto single = makeKalmanEngine(model, true, CovarianceLayout::Automatic);
        Eigen::VectorXd wholeEstimate(rates.cols());
        Eigen::VectorXd singleEstimate(rates.cols());
        whole->processWithLikelihood(rates, wholeEstimate);
        for (Eigen::Index k = 0; k < rates.cols(); ++k) {
            single->processWithLikelihood(rates.middleCols(k, 1), singleEstimate.segment(k, 1));
        }
        EXPECT_LT(relativeTo(wholeEstimate, singleEstimate), 1e-12);
        EXPECT_NEAR(whole->innovationCost(), single->innovationCost(),
                    1e-12 * std::abs(single->innovationCost()));
        EXPECT_GE(single->steadySinceSample(), 0);
        EXPECT_EQ(whole->steadySinceSample(), single->steadySinceSample());
        EXPECT_LT(relativeTo(whole->state(), single->state()), 1e-12);
        EXPECT_LT(relativeTo(whole->covariance(), single->covariance()), 1e-12);
    }
}

// Every block must get the bits of the scalar_joseph_update.hpp update on its own P and x, sample
// by sample: also once a gain has settled (the block then repeats the terms of its last update),
// and after q changes (the full update comes back and settles again).
TEST(CovarianceBlocks, EveryBlockGetsTheBitsOfItsOwnJosephUpdate) {
    for (int n : {2, 3, 6, 10}) {
        const GyroArrayModel array = identicalSpec(n, 6.0, 6000.0, 0.0, 100.0).model();
        // Whether a block settles within the run: the direct model's common mode at q_omega =
        // 1e4 (within some 100 samples), not at q_omega = 1 (after some 10^5); the differencing
        // model has no block of more than one state.
        struct Case {
            ScalarMeasurementModel model;
            int settledBlocks;
        };
        for (const auto& [model, settledBlocks] :
             {Case{directModel(array, 1e4, {}), 1}, Case{directModel(array, 1.0, {}), 0},
              Case{differencingModel(array, {}), 0}}) {
            SCOPED_TRACE(std::to_string(n) + " gyros, " + std::to_string(model.stateCount()) +
                         " states, q " + std::to_string(model.rateIncrementVariance));
            const Eigen::Index states = model.stateCount();
            const Eigen::Index measured = model.measurementCount();
            Eigen::VectorXd x0 = Eigen::VectorXd::Zero(states);
            for (Eigen::Index i = 0; i < states; ++i) {
                x0(i) = 0.1 * std::cos(0.7 * static_cast<double>(i));
            }
            std::optional<detail::CovarianceBlocks> blocks = detail::CovarianceBlocks::find(
                model.processCovariance, model.initialCovariance, model.outputFromState,
                model.noiseVariance, model.rateState);
            if (n == 2 && model.rateState >= 0) {
                EXPECT_FALSE(blocks); // a 2 x 2 block of 3 states: the dense filter is as fast
                continue;
            }
            ASSERT_TRUE(blocks);
            blocks->assign(model.initialCovariance, x0);
            // The reference: each group's own dense P and x, updated one measurement at a time.
            struct Group {
                std::vector<int> states;
                Eigen::MatrixXd p, q;
                Eigen::VectorXd x;
            };
            std::vector<Group> groups;
            for (const std::vector<int>& group : groupsOf(model)) {
                groups.push_back({group, model.initialCovariance(group, group),
                                  model.processCovariance(group, group), x0(group)});
            }
            std::vector<double> a(static_cast<std::size_t>(states));
            std::vector<double> k(a.size());
            std::vector<double> u(a.size());
            const detail::UpdateScratch scratch{a.data(), k.data(), u.data()};
            Eigen::VectorXd z(measured);
            int mostSettled = 0;
            constexpr int kSamples = 4000;
            for (int sample = 0; sample < kSamples; ++sample) {
                // q ten times larger for the second half.
                const double q = model.rateIncrementVariance * (sample < kSamples / 2 ? 1.0 : 10.0);
                const double sqrtQ = std::sqrt(q);
                for (Eigen::Index j = 0; j < measured; ++j) {
                    z(j) = std::sin(0.01 * sample + static_cast<double>(j)) +
                           (sample % 7 == 0 ? 3.0 : 0.0);
                }
                blocks->addProcessCovariance();
                blocks->updateAll(z.data(), q, sqrtQ);
                mostSettled = std::max(mostSettled, blocks->settledBlockCount());
                for (Group& g : groups) {
                    g.p += g.q;
                    const auto size = static_cast<Eigen::Index>(g.states.size());
                    for (Eigen::Index local = 0; local < size; ++local) {
                        const int j = g.states[static_cast<std::size_t>(local)];
                        if (j >= measured) {
                            continue;
                        }
                        const detail::ScalarInnovation expected =
                            j == model.rateState
                                ? detail::josephUpdateWithRateIncrement<Eigen::Dynamic>(
                                      g.p.data(), g.x.data(), size, local, z(j),
                                      model.noiseVariance(j), q, sqrtQ, scratch)
                                : detail::josephUpdate<Eigen::Dynamic>(
                                      g.p.data(), g.x.data(), size, local, z(j),
                                      model.noiseVariance(j), scratch);
                        ASSERT_EQ(blocks->innovation(j).variance, expected.variance);
                        ASSERT_EQ(blocks->innovation(j).normalisedSquare,
                                  expected.normalisedSquare);
                    }
                }
                Eigen::MatrixXd p(states, states);
                Eigen::VectorXd x(states);
                blocks->copyCovarianceTo(p);
                blocks->copyStateTo(x);
                for (const Group& g : groups) {
                    for (std::size_t c = 0; c < g.states.size(); ++c) {
                        ASSERT_EQ(x(g.states[c]), g.x(static_cast<Eigen::Index>(c)));
                        for (std::size_t r = 0; r < g.states.size(); ++r) {
                            ASSERT_EQ(
                                p(g.states[r], g.states[c]),
                                g.p(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)));
                        }
                    }
                }
            }
            EXPECT_EQ(mostSettled, settledBlocks);
        }
    }
}

TEST(CovarianceBlocks, MatchTheDenseFilterFromAZeroInitialCovariance) {
    // The paper's start, P0 = 0: the blocks then come from Q alone.
    const GyroArrayModel array = identicalSpec(6, 6.0, 6000.0, 0.0, 100.0).model();
    const Eigen::MatrixXd rates = simulated(array, 400.0);
    FilterOptions options;
    options.initialBiasVarianceDps2 = 0.0;
    options.initialRateVarianceDps2 = 0.0;
    const ScalarMeasurementModel model = directModel(array, 1e3, options);
    expectBlocksMatchDense(model, rates, 10.0 * model.rateIncrementVariance, true);
}

} // namespace
} // namespace vgyro
