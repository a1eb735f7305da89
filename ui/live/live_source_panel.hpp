#pragma once
// The live-data part of the source panel: serial port and framing, the stream's frame
// format, recording while live, or a file to replay; Connect builds the LiveSource these
// fields describe, hands it over (sourceConnected) and starts it; the panel then shows its
// state and counters until Disconnect. The panel only configures: it never reads data.

#include "ui/live/live_fields.hpp"
#include "ui/live/live_source.hpp"
#include "ui/live/replay_live_source.hpp"
#include "ui/live/serial_settings.hpp"

#include <QTimer>
#include <QWidget>
#include <memory>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QLineEdit;
class QPushButton;
class QRadioButton;

namespace vgyro::ui {

class LiveSourcePanel : public QWidget {
    Q_OBJECT

public:
    using Mode = LiveMode;

    // Frame format presets offered next to the spec field: label and spec.
    struct FormatPreset {
        QString label;
        QString spec;
    };
    static QList<FormatPreset> formatPresets();

    // The ranges of the nominal rate [Hz] and replay speed fields.
    static constexpr double kMaxNominalFsHz = kLiveMaxNominalFsHz;
    static constexpr double kMaxReplaySpeed = kLiveMaxReplaySpeed;

    explicit LiveSourcePanel(QWidget* parent = nullptr);
    ~LiveSourcePanel() override;

    Mode mode() const;
    void setMode(Mode mode);
    // The settings the fields describe. Throws std::invalid_argument (a FrameFormatError
    // for the spec field) whose message names the field, e.g. "frame format: ...".
    SerialSettings serialSettings() const;
    ReplaySettings replaySettings() const;
    // Fills the fields.
    void setSerialSettings(const SerialSettings& settings);
    void setReplaySettings(const ReplaySettings& settings);

    // What every field holds, sensible or not (a session stores them; serialSettings() and
    // replaySettings() are where they are checked).
    using Fields = LiveFields;
    Fields fields() const;
    void setFields(const Fields& fields);

    // The source connected last, while it is connected; null otherwise.
    std::shared_ptr<LiveSource> source() const { return source_; }

public Q_SLOTS:
    // Reads the port list again, keeping the chosen port when it is still there.
    void refreshPorts();
    // Builds the source from the fields, emits sourceConnected and starts it; a field that
    // does not make sense is shown in the status line instead.
    void connectSource();
    // Stops the source and emits sourceDisconnected.
    void disconnectSource();

Q_SIGNALS:
    void sourceConnected(std::shared_ptr<vgyro::ui::LiveSource> source);
    void sourceDisconnected();

private:
    void buildSerialFields(QFormLayout* form);
    void buildFormatFields(QFormLayout* form);
    void buildReplayFields(QFormLayout* form);
    void checkFormatField();
    void updateEnabled();
    void showCounters();
    void showState(LiveSource::State state, const QString& message);
    void showStatus();
    QString chosenPortName() const;
    // The port, baud rate, framing, nominal rate, reconnect and record folder fields.
    void setPortFields(const SerialSettings& settings);

    QRadioButton* serialMode_;
    QRadioButton* replayMode_;
    QComboBox* port_;
    QPushButton* refresh_;
    QComboBox* baud_;
    QComboBox* dataBits_;
    QComboBox* parity_;
    QComboBox* stopBits_;
    QComboBox* flowControl_;
    QCheckBox* reconnect_;
    QComboBox* preset_;
    QLineEdit* formatSpec_;
    QLabel* formatCheck_;
    QDoubleSpinBox* nominalFs_;
    QCheckBox* record_;
    QLineEdit* recordFolder_;
    QPushButton* browseRecordFolder_;
    QLineEdit* replayFile_;
    QPushButton* browseReplayFile_;
    QDoubleSpinBox* speed_;
    QPushButton* connect_;
    QPushButton* disconnect_;
    QLabel* status_;
    QString stateText_; // the source's state and its message
    bool stateIsProblem_ = false;
    QLabel* counters_;
    QTimer counterTimer_;
    std::shared_ptr<LiveSource> source_;
};

} // namespace vgyro::ui
