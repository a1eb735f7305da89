#include "ui/panels/array_model_panel.hpp"

#include "core/model/units.hpp"
#include "ui/panels/log_spin_box.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QSignalBlocker>
#include <QStackedWidget>
#include <QStandardItemModel>
#include <QTableWidget>
#include <stdexcept>

namespace vgyro::ui {

namespace {

enum CorrelationMode { Independent, EqualForAllPairs, Matrix };

constexpr double kDefaultArwDegPerSqrtHour = 6.2; // ADXRS300-like, the paper's gyros
constexpr double kDefaultRrwDegPerHourPerSqrtHour = 100.0;

QDoubleSpinBox* densitySpinBox(const QString& suffix, double value) {
    auto* box = new QDoubleSpinBox;
    box->setRange(0.0, 1e6);
    box->setDecimals(4);
    box->setSuffix(suffix);
    box->setValue(value);
    box->setKeyboardTracking(false);
    return box;
}

double cellValue(const QTableWidget& table, int row, int column) {
    const QTableWidgetItem* item = table.item(row, column);
    bool ok = false;
    const double value = item ? item->text().trimmed().toDouble(&ok) : 0.0;
    if (!ok) {
        throw std::invalid_argument("gyro " + std::to_string(row + 1) + ": '" +
                                    (item ? item->text().toStdString() : std::string()) +
                                    "' in the " + (column == 0 ? "ARW" : "RRW") +
                                    " column is not a number");
    }
    return value;
}

} // namespace

ArrayModelPanel::ArrayModelPanel(QWidget* parent)
    : QWidget(parent)
    , shapeLabel_(new QLabel(QStringLiteral("no data")))
    , sameForAll_(new QCheckBox(QStringLiteral("same noise for all gyros")))
    , noiseStack_(new QStackedWidget)
    , arwAll_(densitySpinBox(QStringLiteral(" deg/sqrt(h)"), kDefaultArwDegPerSqrtHour))
    , rrwAll_(densitySpinBox(QStringLiteral(" deg/h/sqrt(h)"), kDefaultRrwDegPerHourPerSqrtHour))
    , table_(new QTableWidget(0, 2))
    , correlationMode_(new QComboBox)
    , correlationValue_(new QDoubleSpinBox)
    , initialState_(new QComboBox)
    , p0Bias_(new LogSpinBox(1e-12, 1e6))
    , p0Rate_(new LogSpinBox(1e-12, 1e8))
    , problem_(new QLabel) {
    sameForAll_->setChecked(true);
    arwAll_->setToolTip(
        QStringLiteral("angle random walk (white rate noise density) of each gyro"));
    rrwAll_->setToolTip(QStringLiteral("rate random walk (bias drift density) of each gyro"));
    auto* allPage = new QWidget;
    auto* allForm = new QFormLayout(allPage);
    allForm->setContentsMargins(0, 0, 0, 0);
    allForm->addRow(QStringLiteral("ARW"), arwAll_);
    allForm->addRow(QStringLiteral("RRW"), rrwAll_);
    noiseStack_->addWidget(allPage);
    table_->setHorizontalHeaderLabels(
        {QStringLiteral("ARW [deg/sqrt(h)]"), QStringLiteral("RRW [deg/h/sqrt(h)]")});
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    noiseStack_->addWidget(table_);

    correlationMode_->addItem(QStringLiteral("none (independent gyros)"));
    correlationMode_->addItem(QStringLiteral("equal for all pairs"));
    correlationMode_->addItem(QStringLiteral("matrix (from the Allan fit)"));
    correlationValue_->setDecimals(4);
    correlationValue_->setSingleStep(0.05);
    correlationValue_->setKeyboardTracking(false);
    correlationValue_->setToolTip(
        QStringLiteral("correlation coefficient of the gyros' white noise, -1/(N-1) < rho < 1"));

    initialState_->addItem(QStringLiteral("first sample (rate = mean of sample 1)"),
                           static_cast<int>(InitialStateMode::FirstSample));
    initialState_->addItem(QStringLiteral("zero (as in the paper)"),
                           static_cast<int>(InitialStateMode::Zero));
    const FilterOptions defaults;
    p0Bias_->setValue(defaults.initialBiasVarianceDps2);
    p0Bias_->setSuffix(QStringLiteral(" (deg/s)^2"));
    p0Bias_->setToolTip(QStringLiteral("initial variance of each bias state"));
    p0Rate_->setValue(defaults.initialRateVarianceDps2);
    p0Rate_->setSuffix(QStringLiteral(" (deg/s)^2"));
    p0Rate_->setToolTip(QStringLiteral("initial variance of the rate state (direct model)"));
    problem_->setWordWrap(true);
    problem_->setStyleSheet(QStringLiteral("color: #b00020"));
    problem_->hide();

    auto* form = new QFormLayout;
    form->addRow(shapeLabel_);
    form->addRow(sameForAll_);
    form->addRow(noiseStack_);
    form->addRow(QStringLiteral("ARW correlation"), correlationMode_);
    form->addRow(QStringLiteral("rho"), correlationValue_);
    form->addRow(QStringLiteral("initial state"), initialState_);
    form->addRow(QStringLiteral("P0 bias"), p0Bias_);
    form->addRow(QStringLiteral("P0 rate"), p0Rate_);
    form->addRow(problem_);
    setLayout(form);

    const auto emitChanged = [this] { emit changed(); };
    connect(sameForAll_, &QCheckBox::toggled, this, [this] {
        updateMode();
        emit changed();
    });
    connect(arwAll_, &QDoubleSpinBox::valueChanged, this, emitChanged);
    connect(rrwAll_, &QDoubleSpinBox::valueChanged, this, emitChanged);
    connect(table_, &QTableWidget::itemChanged, this, emitChanged);
    connect(correlationMode_, &QComboBox::currentIndexChanged, this, [this] {
        updateMode();
        emit changed();
    });
    connect(correlationValue_, &QDoubleSpinBox::valueChanged, this, emitChanged);
    connect(initialState_, &QComboBox::currentIndexChanged, this, emitChanged);
    connect(p0Bias_, &QDoubleSpinBox::valueChanged, this, emitChanged);
    connect(p0Rate_, &QDoubleSpinBox::valueChanged, this, emitChanged);
    updateMode();
}

void ArrayModelPanel::setArrayShape(int gyroCount, double fsHz) {
    fsHz_ = fsHz;
    shapeLabel_->setText(QStringLiteral("%1 gyros at fs = %2 Hz (from the data)")
                             .arg(gyroCount)
                             .arg(fsHz, 0, 'g', 6));
    if (gyroCount == gyroCount_) {
        return;
    }
    gyroCount_ = gyroCount;
    correlationMatrix_.reset();
    // Keep rho inside the range a valid correlation of N gyros allows.
    correlationValue_->setRange(-1.0 / std::max(1, gyroCount - 1) + 1e-4, 0.9999);
    rebuildTable();
    updateMode();
}

void ArrayModelPanel::rebuildTable() {
    const QSignalBlocker block(table_);
    const int oldRows = table_->rowCount();
    table_->setRowCount(gyroCount_);
    for (int row = oldRows; row < gyroCount_; ++row) {
        table_->setItem(row, 0, new QTableWidgetItem(QString::number(arwAll_->value())));
        table_->setItem(row, 1, new QTableWidgetItem(QString::number(rrwAll_->value())));
        table_->setVerticalHeaderItem(row,
                                      new QTableWidgetItem(QStringLiteral("gyro %1").arg(row + 1)));
    }
}

void ArrayModelPanel::updateMode() {
    noiseStack_->setCurrentIndex(sameForAll_->isChecked() ? 0 : 1);
    correlationValue_->setEnabled(correlationMode_->currentIndex() == EqualForAllPairs);
    auto* model = qobject_cast<QStandardItemModel*>(correlationMode_->model());
    if (model) {
        model->item(Matrix)->setEnabled(correlationMatrix_.has_value());
    }
}

ArrayParameters ArrayModelPanel::parameters() const {
    ArrayParameters p;
    for (int i = 0; i < gyroCount_; ++i) {
        p.arwDegPerSqrtHour.push_back(sameForAll_->isChecked() ? arwAll_->value()
                                                               : cellValue(*table_, i, 0));
        p.rrwDegPerHourPerSqrtHour.push_back(sameForAll_->isChecked() ? rrwAll_->value()
                                                                      : cellValue(*table_, i, 1));
    }
    if (correlationMode_->currentIndex() == EqualForAllPairs) {
        p.equalCorrelation = correlationValue_->value();
    } else if (correlationMode_->currentIndex() == Matrix) {
        p.correlationMatrix = correlationMatrix_;
    }
    p.options = filterOptions();
    return p;
}

void ArrayModelPanel::setNoise(const std::vector<double>& arwDegPerSqrtHour,
                               const std::vector<double>& rrwDegPerHourPerSqrtHour,
                               const std::optional<Eigen::MatrixXd>& correlation) {
    const auto n = static_cast<std::size_t>(gyroCount_);
    if (arwDegPerSqrtHour.size() != n || rrwDegPerHourPerSqrtHour.size() != n ||
        (correlation && correlation->rows() != gyroCount_)) {
        throw std::invalid_argument("the noise values are for " +
                                    std::to_string(arwDegPerSqrtHour.size()) +
                                    " gyros, the data has " + std::to_string(gyroCount_));
    }
    {
        const QSignalBlocker blockTable(table_);
        const QSignalBlocker blockSame(sameForAll_);
        const QSignalBlocker blockMode(correlationMode_);
        bool equal = true;
        for (std::size_t i = 0; i < n; ++i) {
            table_->item(static_cast<int>(i), 0)->setText(QString::number(arwDegPerSqrtHour[i]));
            table_->item(static_cast<int>(i), 1)
                ->setText(QString::number(rrwDegPerHourPerSqrtHour[i]));
            equal = equal && arwDegPerSqrtHour[i] == arwDegPerSqrtHour[0] &&
                    rrwDegPerHourPerSqrtHour[i] == rrwDegPerHourPerSqrtHour[0];
        }
        const QSignalBlocker blockArw(arwAll_);
        const QSignalBlocker blockRrw(rrwAll_);
        if (n > 0) {
            arwAll_->setValue(arwDegPerSqrtHour[0]);
            rrwAll_->setValue(rrwDegPerHourPerSqrtHour[0]);
        }
        sameForAll_->setChecked(equal);
        correlationMatrix_ = correlation;
        correlationMode_->setCurrentIndex(correlation ? Matrix : Independent);
    }
    updateMode();
    emit changed();
}

void ArrayModelPanel::setFilterOptions(const FilterOptions& options) {
    const QSignalBlocker blockState(initialState_);
    const QSignalBlocker blockBias(p0Bias_);
    const QSignalBlocker blockRate(p0Rate_);
    initialState_->setCurrentIndex(initialState_->findData(static_cast<int>(options.initialState)));
    p0Bias_->setValue(options.initialBiasVarianceDps2);
    p0Rate_->setValue(options.initialRateVarianceDps2);
}

void ArrayModelPanel::setParameters(const ArrayParameters& parameters) {
    setFilterOptions(parameters.options);
    setNoise(parameters.arwDegPerSqrtHour, parameters.rrwDegPerHourPerSqrtHour,
             parameters.correlationMatrix);
    if (parameters.equalCorrelation) {
        const QSignalBlocker blockValue(correlationValue_);
        correlationValue_->setValue(*parameters.equalCorrelation);
        correlationMode_->setCurrentIndex(EqualForAllPairs);
    }
}

GyroArrayModel ArrayModelPanel::arrayModel() const {
    if (gyroCount_ < 2) {
        throw std::invalid_argument("no data: the array's size comes from the data");
    }
    const ArrayParameters p = parameters();
    std::vector<GyroNoise> gyros;
    for (std::size_t i = 0; i < p.arwDegPerSqrtHour.size(); ++i) {
        if (!(p.arwDegPerSqrtHour[i] > 0.0) || !(p.rrwDegPerHourPerSqrtHour[i] >= 0.0)) {
            throw std::invalid_argument("gyro " + std::to_string(i + 1) +
                                        ": ARW must be > 0 and RRW >= 0");
        }
        gyros.push_back({units::arwToDpsPerSqrtHz(p.arwDegPerSqrtHour[i]),
                         units::rrwToDpsPerSqrtS(p.rrwDegPerHourPerSqrtHour[i])});
    }
    std::optional<Eigen::MatrixXd> correlation = p.correlationMatrix;
    if (p.equalCorrelation) {
        correlation = Eigen::MatrixXd::Constant(gyroCount_, gyroCount_, *p.equalCorrelation);
        correlation->diagonal().setOnes();
    }
    return GyroArrayModel(std::move(gyros), fsHz_, std::move(correlation));
}

FilterOptions ArrayModelPanel::filterOptions() const {
    FilterOptions options;
    options.initialState = static_cast<InitialStateMode>(initialState_->currentData().toInt());
    options.initialBiasVarianceDps2 = p0Bias_->value();
    options.initialRateVarianceDps2 = p0Rate_->value();
    return options;
}

void ArrayModelPanel::showProblem(const QString& text) {
    problem_->setText(text);
    problem_->setVisible(!text.isEmpty());
}

void ArrayModelPanel::applyFit(const std::vector<double>& arwDegPerSqrtHour,
                               const std::vector<std::optional<double>>& rrwDegPerHourPerSqrtHour,
                               const std::optional<Eigen::MatrixXd>& correlation) {
    ArrayParameters current = parameters();
    for (std::size_t i = 0;
         i < rrwDegPerHourPerSqrtHour.size() && i < current.rrwDegPerHourPerSqrtHour.size(); ++i) {
        if (rrwDegPerHourPerSqrtHour[i]) {
            current.rrwDegPerHourPerSqrtHour[i] = *rrwDegPerHourPerSqrtHour[i];
        }
    }
    setNoise(arwDegPerSqrtHour, current.rrwDegPerHourPerSqrtHour,
             correlation ? correlation : current.correlationMatrix);
}

} // namespace vgyro::ui
