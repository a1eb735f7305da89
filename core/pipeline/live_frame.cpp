#include "core/pipeline/live_frame.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vgyro {

namespace {

// The samples [begin, end) that fall into one pixel column, and the column's two time stamps.
struct ColumnSpan {
    Eigen::Index begin = 0;
    Eigen::Index end = 0;
    double firstTimeS = 0.0;
    double secondTimeS = 0.0;
};

std::vector<ColumnSpan> columnSpans(const TimeAxis& timeS, int columns) {
    const double startS = timeS(0);
    const double widthS = (timeS(timeS.size() - 1) - startS) / columns;
    std::vector<ColumnSpan> spans;
    spans.reserve(static_cast<std::size_t>(columns));
    long current = -1;
    for (Eigen::Index k = 0; k < timeS.size(); ++k) {
        const long column = std::min<long>(
            columns - 1, static_cast<long>(std::floor((timeS(k) - startS) / widthS)));
        if (column != current) {
            if (!spans.empty()) {
                spans.back().end = k;
            }
            const double left = startS + static_cast<double>(column) * widthS;
            spans.push_back({k, k, left + 0.25 * widthS, left + 0.75 * widthS});
            current = column;
        }
    }
    spans.back().end = timeS.size();
    return spans;
}

// values[k * stride] of every sample decimated: per column the lowest and the highest finite
// value in time order, written to out[2 c * outStride] and out[(2 c + 1) * outStride].
template <typename Scalar>
void decimateSeries(const Scalar* values, Eigen::Index stride, const std::vector<ColumnSpan>& spans,
                    Scalar* out, Eigen::Index outStride) {
    for (std::size_t c = 0; c < spans.size(); ++c) {
        Eigen::Index low = -1;
        Eigen::Index high = -1;
        for (Eigen::Index k = spans[c].begin; k < spans[c].end; ++k) {
            const Scalar v = values[k * stride];
            if (!std::isfinite(v)) {
                continue;
            }
            low = (low < 0 || v < values[low * stride]) ? k : low;
            high = (high < 0 || v > values[high * stride]) ? k : high;
        }
        const Scalar nan = std::numeric_limits<Scalar>::quiet_NaN();
        const Scalar lowValue = low < 0 ? nan : values[low * stride];
        const Scalar highValue = high < 0 ? nan : values[high * stride];
        const bool lowFirst = low <= high;
        const auto at = static_cast<Eigen::Index>(2 * c);
        out[at * outStride] = lowFirst ? lowValue : highValue;
        out[(at + 1) * outStride] = lowFirst ? highValue : lowValue;
    }
}

template <typename Vector>
Vector decimateVector(const Vector& values, const std::vector<ColumnSpan>& spans) {
    Vector out(static_cast<Eigen::Index>(2 * spans.size()));
    decimateSeries(values.data(), 1, spans, out.data(), 1);
    return out;
}

// Each row of an N x K matrix on its own.
Eigen::MatrixXd decimateRows(const Eigen::MatrixXd& rows, const std::vector<ColumnSpan>& spans) {
    Eigen::MatrixXd out(rows.rows(), static_cast<Eigen::Index>(2 * spans.size()));
    for (Eigen::Index i = 0; i < rows.rows(); ++i) {
        decimateSeries(rows.data() + i, rows.rows(), spans, out.data() + i, out.rows());
    }
    return out;
}

template <typename Vector>
std::shared_ptr<const Vector> decimated(const std::shared_ptr<const Vector>& v,
                                        const std::vector<ColumnSpan>& spans) {
    return v ? std::make_shared<const Vector>(decimateVector(*v, spans)) : nullptr;
}

} // namespace

FusionResultPtr decimateToColumns(const FusionResultPtr& full, int columns) {
    const Recording& samples = *full->request.recording;
    const Eigen::Index count = samples.sampleCount();
    if (columns < 1 || count <= 2 * static_cast<Eigen::Index>(columns) ||
        !(samples.timeS(count - 1) > samples.timeS(0))) {
        return full;
    }
    const std::vector<ColumnSpan> spans = columnSpans(samples.timeS, columns);
    auto recording = std::make_shared<Recording>(samples);
    Eigen::VectorXd timeS(static_cast<Eigen::Index>(2 * spans.size()));
    for (std::size_t c = 0; c < spans.size(); ++c) {
        timeS(static_cast<Eigen::Index>(2 * c)) = spans[c].firstTimeS;
        timeS(static_cast<Eigen::Index>(2 * c + 1)) = spans[c].secondTimeS;
    }
    recording->timeS = std::move(timeS);
    recording->ratesDps = decimateRows(samples.ratesDps, spans);
    if (samples.referenceDps) {
        recording->referenceDps = decimateVector(*samples.referenceDps, spans);
    }
    auto display = std::make_shared<FusionResult>(*full);
    display->request.recording = std::move(recording);
    display->directDps = decimated(full->directDps, spans);
    display->differencingDps = decimated(full->differencingDps, spans);
    display->referenceDps = decimated(full->referenceDps, spans);
    display->adaptiveDps = decimated(full->adaptiveDps, spans);
    display->adaptiveQOmegaDegH = decimated(full->adaptiveQOmegaDegH, spans);
    return display;
}

} // namespace vgyro
