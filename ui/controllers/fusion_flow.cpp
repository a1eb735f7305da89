#include "ui/controllers/fusion_flow.hpp"

#include "core/pipeline/result_files.hpp"
#include "ui/panels/array_model_panel.hpp"
#include "ui/panels/filter_panel.hpp"
#include "ui/views/table_model.hpp"

#include <QLabel>

namespace vgyro::ui {

FusionFlow::FusionFlow(const FlowViews& views, QObject* parent)
    : QObject(parent)
    , views_(views) {}

std::optional<GyroArrayModel> FusionFlow::panelArrayModel() const {
    try {
        GyroArrayModel array = views_.array->arrayModel();
        views_.array->showProblem({});
        return array;
    } catch (const std::invalid_argument& error) {
        views_.array->showProblem(QString::fromUtf8(error.what()));
        return std::nullopt;
    }
}

void FusionFlow::showStatistics(const FusionResultPtr& result, const QString& spanText) const {
    views_.statistics->setTable(statisticsTable({result}, sourceTitle().toStdString()));
    views_.statisticsSpan->setText(spanText);
    views_.filter->showResponse(result->bandwidth.hz, result->bandwidth.converged, result->dcGain,
                                result->request.recording->fsHz);
}

} // namespace vgyro::ui
