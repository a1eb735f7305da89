#include "core/filters/kalman_engine.hpp"

#include "core/filters/array_kalman_engine.hpp"
#include "core/widest_simd.hpp"

#include <stdexcept>
#include <utility>

namespace vgyro::detail {

namespace {

// Adds decoupled dummy states (no noise, unit variance, not measured, no output) so the
// fixed-size matrices have an even size: Eigen then vectorises every row and column,
// which makes the time-varying filter about twice as fast for the usual N = 6.
ScalarMeasurementModel padded(const ScalarMeasurementModel& model, int stateCount) {
    const int s = model.stateCount();
    if (stateCount == s) {
        return model;
    }
    ScalarMeasurementModel p = model;
    const auto grow = [&](Eigen::MatrixXd& m, double diagonal) {
        Eigen::MatrixXd g = Eigen::MatrixXd::Zero(stateCount, stateCount);
        g.topLeftCorner(s, s) = m;
        g.bottomRightCorner(stateCount - s, stateCount - s).diagonal().setConstant(diagonal);
        m = g;
    };
    grow(p.processCovariance, 0.0);
    grow(p.initialCovariance, 1.0);
    grow(p.toPhysicalState, 1.0);
    p.outputFromState.conservativeResizeLike(Eigen::VectorXd::Zero(stateCount));
    p.initialState.conservativeResizeLike(Eigen::VectorXd::Zero(stateCount));
    return p;
}

// The per-sample loop with everything it calls inlined, in one version per vector width: the
// covariance updates are plain loops that the compiler widens, and every version gives the
// same bits.
template <bool WithLikelihood, int S, int N, int M>
VGYRO_WIDEST_SIMD_FLATTENED void processBlock(ArrayKalmanEngine<S, N, M>& engine,
                                              const Eigen::Ref<const Eigen::MatrixXd>& readings,
                                              Eigen::Ref<Eigen::VectorXd> estimate) {
    engine.template process<WithLikelihood>(readings, estimate);
}

template <int S, int N, int M> class SizedEngine final : public KalmanEngine {
public:
    SizedEngine(const ScalarMeasurementModel& model, bool fast, CovarianceLayout layout)
        : engine_(padded(model, S == Eigen::Dynamic ? model.stateCount() : S), fast, layout)
        , modelStates_(model.stateCount()) {}
    void process(const Eigen::Ref<const Eigen::MatrixXd>& readings,
                 Eigen::Ref<Eigen::VectorXd> estimate) override {
        processBlock<false>(engine_, readings, estimate);
    }
    void processWithLikelihood(const Eigen::Ref<const Eigen::MatrixXd>& readings,
                               Eigen::Ref<Eigen::VectorXd> estimate) override {
        processBlock<true>(engine_, readings, estimate);
    }
    double innovationCost() const override { return engine_.innovationCost(); }
    void reset() override { engine_.reset(); }
    void setInitialState(const Eigen::VectorXd& x0) override {
        auto xPadded = engine_.state();
        xPadded.setZero();
        xPadded.head(modelStates_) = x0;
        engine_.setInitialState(xPadded);
    }
    void setRateIncrementVariance(double q) override { engine_.setRateIncrementVariance(q); }
    bool isSteady() const override { return engine_.isSteady(); }
    bool hasCovarianceBlocks() const override { return engine_.hasCovarianceBlocks(); }
    long long sampleCount() const override { return engine_.sampleCount(); }
    long long steadySinceSample() const override { return engine_.steadySinceSample(); }
    Eigen::VectorXd state() const override { return engine_.state().head(modelStates_); }
    Eigen::MatrixXd covariance() const override {
        return engine_.covariance().topLeftCorner(modelStates_, modelStates_);
    }
    std::optional<ModalForm> modalForm() const override {
        std::optional<ModalForm> form = engine_.modalForm();
        if (form) {
            form->gain.conservativeResize(modelStates_, Eigen::NoChange); // padding has none
        }
        return form;
    }

private:
    ArrayKalmanEngine<S, N, M> engine_;
    int modelStates_;
};

constexpr int evenSize(int states) {
    return states + states % 2;
}

template <int N>
std::unique_ptr<KalmanEngine> makeSized(const ScalarMeasurementModel& model, bool fast,
                                        CovarianceLayout layout, bool direct) {
    if (direct) {
        return std::make_unique<SizedEngine<evenSize(N + 1), N, N>>(model, fast, layout);
    }
    return std::make_unique<SizedEngine<evenSize(N), N, N - 1>>(model, fast, layout);
}

} // namespace

std::unique_ptr<KalmanEngine> makeKalmanEngine(const ScalarMeasurementModel& model,
                                               bool steadyStateFastPath, CovarianceLayout layout) {
    const int n = model.readingCount();
    const bool direct = model.stateCount() == n + 1 && model.measurementCount() == n;
    const bool differencing = model.stateCount() == n && model.measurementCount() == n - 1;
    if (!direct && !differencing) {
        throw std::invalid_argument("Kalman engine: unsupported model shape");
    }
    switch (n) {
    case 2:
        return makeSized<2>(model, steadyStateFastPath, layout, direct);
    case 3:
        return makeSized<3>(model, steadyStateFastPath, layout, direct);
    case 4:
        return makeSized<4>(model, steadyStateFastPath, layout, direct);
    case 5:
        return makeSized<5>(model, steadyStateFastPath, layout, direct);
    case 6:
        return makeSized<6>(model, steadyStateFastPath, layout, direct);
    case 7:
        return makeSized<7>(model, steadyStateFastPath, layout, direct);
    case 8:
        return makeSized<8>(model, steadyStateFastPath, layout, direct);
    default:
        return std::make_unique<SizedEngine<Eigen::Dynamic, Eigen::Dynamic, Eigen::Dynamic>>(
            model, steadyStateFastPath, layout);
    }
}

} // namespace vgyro::detail
