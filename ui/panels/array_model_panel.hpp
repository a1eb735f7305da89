#pragma once
// The array model the filters use: per-gyro ARW and RRW (one value for all gyros or a table),
// the ARW correlation, and the filters' initial state. N and fs come from the data.

#include "core/filters/filter_options.hpp"
#include "core/model/gyro_array.hpp"
#include "ui/panels/array_parameters.hpp"

#include <Eigen/Core>
#include <QWidget>
#include <optional>
#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QStackedWidget;
class QTableWidget;

namespace vgyro::ui {

class LogSpinBox;

// The panel's contents in data-sheet units, as stored in a session.
class ArrayModelPanel : public QWidget {
    Q_OBJECT
public:
    explicit ArrayModelPanel(QWidget* parent = nullptr);

    // A new source: N gyros at fsHz; keeps the noise values when N is unchanged.
    void setArrayShape(int gyroCount, double fsHz);
    int gyroCount() const { return gyroCount_; }

    ArrayParameters parameters() const;
    // Throws std::invalid_argument when the vectors do not have one entry per gyro.
    void setParameters(const ArrayParameters& parameters);
    // The noise of every gyro from a fit (Allan "apply"), leaving the filter options alone.
    void setNoise(const std::vector<double>& arwDegPerSqrtHour,
                  const std::vector<double>& rrwDegPerHourPerSqrtHour,
                  const std::optional<Eigen::MatrixXd>& correlation);

    // An Allan fit: every gyro's ARW, the RRW where the fit found one (the others keep
    // theirs) and the correlation when given (else the current one stays). Throws as setNoise.
    void applyFit(const std::vector<double>& arwDegPerSqrtHour,
                  const std::vector<std::optional<double>>& rrwDegPerHourPerSqrtHour,
                  const std::optional<Eigen::MatrixXd>& correlation);

    // Throws std::invalid_argument with the reason when the parameters are not a valid model.
    GyroArrayModel arrayModel() const;
    FilterOptions filterOptions() const;
    // Without emitting changed (like setParameters).
    void setFilterOptions(const FilterOptions& options);

    // Shows why the current values are not a valid model, or nothing.
    void showProblem(const QString& text);

signals:
    void changed();

private:
    void rebuildTable();
    void updateMode();

    int gyroCount_ = 0;
    double fsHz_ = 0.0;
    QLabel* shapeLabel_;
    QCheckBox* sameForAll_;
    QStackedWidget* noiseStack_;
    QDoubleSpinBox* arwAll_;
    QDoubleSpinBox* rrwAll_;
    QTableWidget* table_;
    QComboBox* correlationMode_;
    QDoubleSpinBox* correlationValue_;
    std::optional<Eigen::MatrixXd> correlationMatrix_;
    QComboBox* initialState_;
    LogSpinBox* p0Bias_;
    LogSpinBox* p0Rate_;
    QLabel* problem_;
};

} // namespace vgyro::ui
