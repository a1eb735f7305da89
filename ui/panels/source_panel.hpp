#pragma once
// Where the data come from: a recorded file, or the simulator with one of the paper's
// presets. Shows what is loaded; the live serial panel is added below when it exists.

#include <QWidget>
#include <cstdint>

class QComboBox;
class QLabel;
class QSpinBox;
class QVBoxLayout;

namespace vgyro::ui {

class SourcePanel : public QWidget {
    Q_OBJECT
public:
    explicit SourcePanel(QWidget* parent = nullptr);

    // The loaded source in words ("table5.csv: 6 gyros, 6000 samples at 100 Hz").
    void showSource(const QString& description);
    // A widget placed under the file and simulation rows (the live serial panel).
    void addSection(const QString& title, QWidget* section);

    QString scenarioName() const;
    std::uint64_t seed() const;

signals:
    void openFileRequested();
    void columnMappingRequested();
    void simulateRequested(const QString& scenarioName, std::uint64_t seed);

private:
    QLabel* description_;
    QComboBox* scenario_;
    QSpinBox* seed_;
    QVBoxLayout* layout_;
};

} // namespace vgyro::ui
