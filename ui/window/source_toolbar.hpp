#pragma once
// Where the data come from, as a toolbar above the plots: open a recorded file and its column
// mapping, simulate one of the paper's presets with a seed, and show the live panel (serial
// port or replay). What is loaded is said in the status bar.

#include <QToolBar>
#include <cstdint>

class QAction;
class QComboBox;
class QSpinBox;

namespace vgyro::ui {

class SourceToolBar : public QToolBar {
    Q_OBJECT
public:
    // liveToggle: the action that shows the live panel (its dock's toggle action).
    explicit SourceToolBar(QAction* liveToggle, QWidget* parent = nullptr);

    QString scenarioName() const;
    std::uint64_t seed() const;

signals:
    void openFileRequested();
    void columnMappingRequested();
    void simulateRequested(const QString& scenarioName, std::uint64_t seed);

private:
    QComboBox* scenario_;
    QSpinBox* seed_;
};

} // namespace vgyro::ui
