#include "ui/panels/source_panel.hpp"

#include "core/sim/scenarios.hpp"

#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

namespace vgyro::ui {

SourcePanel::SourcePanel(QWidget* parent)
    : QWidget(parent)
    , description_(new QLabel(QStringLiteral("no data loaded")))
    , scenario_(new QComboBox)
    , seed_(new QSpinBox)
    , layout_(new QVBoxLayout(this)) {
    description_->setWordWrap(true);
    description_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    auto* open = new QPushButton(QStringLiteral("Open file..."));
    open->setToolTip(QStringLiteral("a CSV/TSV/text log or a MATLAB .mat file (Ctrl+O)"));
    auto* mapping = new QPushButton(QStringLiteral("Column mapping..."));
    mapping->setToolTip(
        QStringLiteral("which column is time, reference or a gyro, the delimiter, scale and "
                       "offset of the last file opened (Ctrl+M); remembered per file layout"));

    for (const std::string& name : scenarioNames()) {
        const Scenario preset = scenario(name, 0);
        scenario_->addItem(QString::fromStdString(name));
        scenario_->setItemData(scenario_->count() - 1, QString::fromStdString(preset.description),
                               Qt::ToolTipRole);
    }
    scenario_->setCurrentText(QStringLiteral("table5-turntable-swing"));
    seed_->setRange(0, 1 << 30);
    seed_->setValue(1);
    seed_->setToolTip(QStringLiteral("random seed: the same seed gives the same samples"));
    auto* simulate = new QPushButton(QStringLiteral("Simulate"));

    auto* fileGroup = new QGroupBox(QStringLiteral("Recorded file"));
    auto* fileLayout = new QVBoxLayout(fileGroup);
    fileLayout->addWidget(open);
    fileLayout->addWidget(mapping);
    auto* simGroup = new QGroupBox(QStringLiteral("Simulated array"));
    auto* simForm = new QFormLayout(simGroup);
    simForm->addRow(QStringLiteral("preset"), scenario_);
    simForm->addRow(QStringLiteral("seed"), seed_);
    simForm->addRow(simulate);

    layout_->addWidget(description_);
    layout_->addWidget(fileGroup);
    layout_->addWidget(simGroup);
    layout_->addStretch();

    connect(open, &QPushButton::clicked, this, &SourcePanel::openFileRequested);
    connect(mapping, &QPushButton::clicked, this, &SourcePanel::columnMappingRequested);
    connect(simulate, &QPushButton::clicked, this,
            [this] { emit simulateRequested(scenarioName(), seed()); });
}

void SourcePanel::showSource(const QString& description) {
    description_->setText(description);
}

void SourcePanel::addSection(const QString& title, QWidget* section) {
    auto* group = new QGroupBox(title);
    auto* layout = new QVBoxLayout(group);
    layout->addWidget(section);
    layout_->insertWidget(layout_->count() - 1, group);
}

QString SourcePanel::scenarioName() const {
    return scenario_->currentText();
}

std::uint64_t SourcePanel::seed() const {
    return static_cast<std::uint64_t>(seed_->value());
}

} // namespace vgyro::ui
