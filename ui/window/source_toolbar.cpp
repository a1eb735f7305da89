#include "ui/window/source_toolbar.hpp"

#include "core/sim/scenarios.hpp"

#include <QAction>
#include <QComboBox>
#include <QLabel>
#include <QSpinBox>

namespace vgyro::ui {

SourceToolBar::SourceToolBar(QAction* liveToggle, QWidget* parent)
    : QToolBar(QStringLiteral("Source"), parent)
    , scenario_(new QComboBox)
    , seed_(new QSpinBox) {
    setObjectName(QStringLiteral("sourceToolBar"));
    setToolButtonStyle(Qt::ToolButtonTextOnly);
    QAction* open =
        addAction(QStringLiteral("Open file..."), this, &SourceToolBar::openFileRequested);
    open->setObjectName(QStringLiteral("openFile"));
    open->setToolTip(QStringLiteral("Open a CSV/TSV/text log or a MATLAB .mat file (Ctrl+O)"));
    QAction* mapping = addAction(QStringLiteral("Column mapping..."), this,
                                 &SourceToolBar::columnMappingRequested);
    mapping->setObjectName(QStringLiteral("columnMapping"));
    mapping->setToolTip(
        QStringLiteral("Which column is time, reference or a gyro, the delimiter, scale and "
                       "offset of the last file opened (Ctrl+M); remembered per file layout"));
    addSeparator();

    for (const std::string& name : scenarioNames()) {
        const Scenario preset = scenario(name, 0);
        scenario_->addItem(QString::fromStdString(name));
        scenario_->setItemData(scenario_->count() - 1, QString::fromStdString(preset.description),
                               Qt::ToolTipRole);
    }
    scenario_->setObjectName(QStringLiteral("scenario"));
    scenario_->setCurrentText(QStringLiteral("table5-turntable-swing"));
    scenario_->setToolTip(QStringLiteral("The simulated array: one of the paper's presets"));
    seed_->setObjectName(QStringLiteral("seed"));
    seed_->setRange(0, 1 << 30);
    seed_->setValue(1);
    seed_->setToolTip(QStringLiteral("Random seed: the same seed gives the same samples"));
    addWidget(new QLabel(QStringLiteral(" preset ")));
    addWidget(scenario_);
    addWidget(new QLabel(QStringLiteral(" seed ")));
    addWidget(seed_);
    QAction* simulate = addAction(QStringLiteral("Simulate"), this,
                                  [this] { emit simulateRequested(scenarioName(), seed()); });
    simulate->setObjectName(QStringLiteral("simulate"));
    simulate->setToolTip(QStringLiteral("Simulate the preset's array with this seed"));
    addSeparator();

    liveToggle->setText(QStringLiteral("Live..."));
    liveToggle->setToolTip(
        QStringLiteral("Show the live panel: a serial port or a file replayed as a stream"));
    addAction(liveToggle);
}

QString SourceToolBar::scenarioName() const {
    return scenario_->currentText();
}

std::uint64_t SourceToolBar::seed() const {
    return static_cast<std::uint64_t>(seed_->value());
}

} // namespace vgyro::ui
