#include "ui/controllers/fusion_flow.hpp"

#include "core/pipeline/result_files.hpp"
#include "ui/panels/array_model_panel.hpp"
#include "ui/panels/filter_panel.hpp"
#include "ui/views/table_model.hpp"

#include <QLabel>
#include <utility>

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

Table FusionFlow::statistics(const FusionResultPtr& result) const {
    Table table = statisticsTable({result}, sourceTitle().toStdString());
    if (note_ && note_->appliesTo(*result)) {
        table.addComment("note: " + note_->text);
    }
    return table;
}

void FusionFlow::setStatisticsNote(std::optional<StatisticsNote> note) {
    note_ = std::move(note);
    if (const FusionResultPtr result = lastResult()) {
        views_.statistics->setTable(statistics(result));
    }
}

void FusionFlow::showStatistics(const FusionResultPtr& result, const QString& spanText) const {
    views_.statistics->setTable(statistics(result));
    views_.statisticsSpan->setText(spanText);
    views_.filter->showResponse(result->bandwidth.hz, result->bandwidth.converged, result->dcGain,
                                result->request.recording->fsHz);
}

} // namespace vgyro::ui
