#include "ui/live/live_source_panel.hpp"

#include "ui/live/serial_live_source.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QIntValidator>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPushButton>
#include <QRadioButton>
#include <QVBoxLayout>

namespace vgyro::ui {
namespace {

constexpr int kCounterRefreshMs = 250;

template <typename Widget> Widget* named(Widget* widget, const char* name, const QString& tip) {
    widget->setObjectName(QString::fromLatin1(name));
    widget->setToolTip(tip);
    return widget;
}

template <typename Value> void selectData(QComboBox* combo, Value value) {
    const int index = combo->findData(QVariant::fromValue(value));
    if (index >= 0) {
        combo->setCurrentIndex(index);
    }
}

template <typename Value> Value currentData(const QComboBox* combo) {
    return combo->currentData().value<Value>();
}

QString stateName(LiveSource::State state) {
    switch (state) {
    case LiveSource::State::Idle:
        return QStringLiteral("idle");
    case LiveSource::State::Connecting:
        return QStringLiteral("connecting");
    case LiveSource::State::Running:
        return QStringLiteral("running");
    case LiveSource::State::Reconnecting:
        return QStringLiteral("reconnecting");
    case LiveSource::State::Finished:
        return QStringLiteral("finished");
    case LiveSource::State::Failed:
        return QStringLiteral("failed");
    }
    return {};
}

} // namespace

QList<LiveSourcePanel::FormatPreset> LiveSourcePanel::formatPresets() {
    return {
        {QStringLiteral("ASCII: 6 gyros [deg/s], comma separated"),
         QStringLiteral("ascii:gyros=6,sep=comma")},
        {QStringLiteral("ASCII: counter, time [s], 6 gyros, reference [deg/s]"),
         QStringLiteral("ascii:gyros=6,sep=comma,counter,time,reference")},
        {QStringLiteral("Binary: 6 x int16 LE at 0.01 deg/s, sync AA55, 16-bit counter, CRC-16"),
         QStringLiteral("binary:gyros=6,type=int16,order=le,sync=AA55,counter=16,checksum=crc16,"
                        "scale=0.01")},
        {QStringLiteral("Binary: 16 x float32 LE [deg/s], sync AA55, 32-bit counter, sum8"),
         QStringLiteral("binary:gyros=16,type=float32,order=le,sync=AA55,counter=32,"
                        "checksum=sum8")},
    };
}

LiveSourcePanel::LiveSourcePanel(QWidget* parent)
    : QWidget(parent)
    , counterTimer_(this) {
    auto* layout = new QVBoxLayout(this);
    auto* modes = new QHBoxLayout;
    serialMode_ = named(new QRadioButton(QStringLiteral("Serial port")), "serialMode",
                        QStringLiteral("Read a live stream from an array board"));
    replayMode_ = named(new QRadioButton(QStringLiteral("Replay file")), "replayMode",
                        QStringLiteral("Play a recorded file through the live pipeline"));
    serialMode_->setChecked(true);
    modes->addWidget(serialMode_);
    modes->addWidget(replayMode_);
    layout->addLayout(modes);

    auto* serialBox = new QGroupBox(QStringLiteral("Serial port"));
    auto* serialForm = new QFormLayout(serialBox);
    buildSerialFields(serialForm);
    layout->addWidget(serialBox);

    auto* formatBox = new QGroupBox(QStringLiteral("Stream"));
    auto* formatForm = new QFormLayout(formatBox);
    buildFormatFields(formatForm);
    layout->addWidget(formatBox);

    auto* replayBox = new QGroupBox(QStringLiteral("Replay"));
    auto* replayForm = new QFormLayout(replayBox);
    buildReplayFields(replayForm);
    layout->addWidget(replayBox);

    auto* buttons = new QHBoxLayout;
    connect_ = named(new QPushButton(QStringLiteral("Connect")), "connect",
                     QStringLiteral("Open the port or file and start the live stream"));
    disconnect_ = named(new QPushButton(QStringLiteral("Disconnect")), "disconnect",
                        QStringLiteral("Stop the live stream and close the port or file"));
    buttons->addWidget(connect_);
    buttons->addWidget(disconnect_);
    layout->addLayout(buttons);
    status_ = named(new QLabel, "status", QStringLiteral("State of the live source"));
    status_->setWordWrap(true);
    counters_ = named(new QLabel, "counters",
                      QStringLiteral("Frames decoded, frames rejected, checksum failures, samples "
                                     "the frame counter says were dropped, bytes read"));
    counters_->setWordWrap(true);
    layout->addWidget(status_);
    layout->addWidget(counters_);
    layout->addStretch();

    connect(serialMode_, &QRadioButton::toggled, this, &LiveSourcePanel::updateEnabled);
    connect(record_, &QCheckBox::toggled, this, &LiveSourcePanel::updateEnabled);
    connect(connect_, &QPushButton::clicked, this, &LiveSourcePanel::connectSource);
    connect(disconnect_, &QPushButton::clicked, this, &LiveSourcePanel::disconnectSource);
    counterTimer_.setInterval(kCounterRefreshMs);
    connect(&counterTimer_, &QTimer::timeout, this, &LiveSourcePanel::showCounters);
    refreshPorts();
    checkFormatField();
    updateEnabled();
}

LiveSourcePanel::~LiveSourcePanel() {
    if (source_) {
        source_->disconnect(this);
    }
}

void LiveSourcePanel::buildSerialFields(QFormLayout* form) {
    auto* portRow = new QHBoxLayout;
    port_ = named(new QComboBox, "port",
                  QStringLiteral("The serial port of the board; type a device path (e.g. "
                                 "/dev/pts/3) for ports not in the list"));
    port_->setEditable(true);
    port_->setInsertPolicy(QComboBox::NoInsert);
    port_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    refresh_ = named(new QPushButton(QStringLiteral("Refresh")), "refreshPorts",
                     QStringLiteral("List the serial ports again (after plugging a device in)"));
    portRow->addWidget(port_, 1);
    portRow->addWidget(refresh_);
    form->addRow(QStringLiteral("Port"), portRow);
    connect(refresh_, &QPushButton::clicked, this, &LiveSourcePanel::refreshPorts);

    baud_ = named(new QComboBox, "baud",
                  QStringLiteral("Line speed in baud [Bd, bits per second]; it must match the "
                                 "board's. Other values can be typed."));
    baud_->setEditable(true);
    baud_->setValidator(new QIntValidator(1, 100000000, baud_));
    for (const int rate :
         {9600, 19200, 38400, 57600, 115200, 230400, 460800, 921600, 1000000, 2000000, 3000000}) {
        baud_->addItem(QString::number(rate));
    }
    baud_->setCurrentText(QStringLiteral("115200"));
    form->addRow(QStringLiteral("Baud rate [Bd]"), baud_);

    auto* framing = new QHBoxLayout;
    dataBits_ = named(new QComboBox, "dataBits", QStringLiteral("Data bits per character"));
    for (const auto bits :
         {QSerialPort::Data8, QSerialPort::Data7, QSerialPort::Data6, QSerialPort::Data5}) {
        dataBits_->addItem(QString::number(static_cast<int>(bits)), QVariant::fromValue(bits));
    }
    parity_ = named(new QComboBox, "parity", QStringLiteral("Parity bit"));
    parity_->addItem(QStringLiteral("no parity"), QVariant::fromValue(QSerialPort::NoParity));
    parity_->addItem(QStringLiteral("even"), QVariant::fromValue(QSerialPort::EvenParity));
    parity_->addItem(QStringLiteral("odd"), QVariant::fromValue(QSerialPort::OddParity));
    parity_->addItem(QStringLiteral("space"), QVariant::fromValue(QSerialPort::SpaceParity));
    parity_->addItem(QStringLiteral("mark"), QVariant::fromValue(QSerialPort::MarkParity));
    stopBits_ = named(new QComboBox, "stopBits", QStringLiteral("Stop bits per character"));
    stopBits_->addItem(QStringLiteral("1 stop"), QVariant::fromValue(QSerialPort::OneStop));
    stopBits_->addItem(QStringLiteral("1.5 stop"),
                       QVariant::fromValue(QSerialPort::OneAndHalfStop));
    stopBits_->addItem(QStringLiteral("2 stop"), QVariant::fromValue(QSerialPort::TwoStop));
    framing->addWidget(dataBits_);
    framing->addWidget(parity_);
    framing->addWidget(stopBits_);
    form->addRow(QStringLiteral("Framing"), framing);

    flowControl_ = named(new QComboBox, "flowControl",
                         QStringLiteral("Hardware (RTS/CTS) or software (XON/XOFF) flow control"));
    flowControl_->addItem(QStringLiteral("none"), QVariant::fromValue(QSerialPort::NoFlowControl));
    flowControl_->addItem(QStringLiteral("hardware (RTS/CTS)"),
                          QVariant::fromValue(QSerialPort::HardwareControl));
    flowControl_->addItem(QStringLiteral("software (XON/XOFF)"),
                          QVariant::fromValue(QSerialPort::SoftwareControl));
    form->addRow(QStringLiteral("Flow control"), flowControl_);

    reconnect_ = named(new QCheckBox(QStringLiteral("Reconnect automatically")), "reconnect",
                       QStringLiteral("After an unplug, find the same device again (by its "
                                      "serial number when it has one) and carry on in a "
                                      "new segment"));
    reconnect_->setChecked(SerialSettings{}.autoReconnect);
    form->addRow(reconnect_);

    auto* recordRow = new QHBoxLayout;
    record_ = named(new QCheckBox(QStringLiteral("Record to")), "record",
                    QStringLiteral("Save the raw bytes (.bin) and the decoded samples (.csv) "
                                   "while live; written at least every second"));
    recordFolder_ = named(new QLineEdit(QDir::homePath()), "recordFolder",
                          QStringLiteral("Folder for the recordings; new files are named by "
                                         "date and time, nothing is overwritten"));
    browseRecordFolder_ = named(new QPushButton(QStringLiteral("...")), "browseRecordFolder",
                                QStringLiteral("Choose the recording folder"));
    recordRow->addWidget(record_);
    recordRow->addWidget(recordFolder_, 1);
    recordRow->addWidget(browseRecordFolder_);
    form->addRow(QStringLiteral("Recording"), recordRow);
    connect(browseRecordFolder_, &QPushButton::clicked, this, [this] {
        const QString folder = QFileDialog::getExistingDirectory(
            this, QStringLiteral("Recording folder"), recordFolder_->text());
        if (!folder.isEmpty()) {
            recordFolder_->setText(folder);
        }
    });
}

void LiveSourcePanel::buildFormatFields(QFormLayout* form) {
    preset_ = named(new QComboBox, "formatPreset",
                    QStringLiteral("Common frame formats; pick one to fill the spec field"));
    // Its labels are long: the combo is as narrow as the dock, the list as wide as they are.
    preset_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    preset_->setMinimumContentsLength(12);
    preset_->addItem(QStringLiteral("(presets)"), QString());
    for (const FormatPreset& preset : formatPresets()) {
        preset_->addItem(preset.label, preset.spec);
    }
    form->addRow(QStringLiteral("Preset"), preset_);

    formatSpec_ = named(
        new QLineEdit(formatPresets().front().spec), "formatSpec",
        QStringLiteral("Frame format spec. ascii:gyros=N,sep=comma|semicolon|tab|space[,counter]"
                       "[,time][,reference][,scale=deg/s per unit] or binary:gyros=N,"
                       "type=int16|int32|float32,order=le|be,sync=HEX[,counter=8|16|32]"
                       "[,reference][,checksum=sum8|xor|crc16][,scale=deg/s per count]"));
    form->addRow(QStringLiteral("Frame format"), formatSpec_);
    formatCheck_ = named(new QLabel, "formatCheck", QStringLiteral("What the spec describes"));
    formatCheck_->setWordWrap(true);
    form->addRow(QString(), formatCheck_);
    connect(preset_, &QComboBox::activated, this, [this](int index) {
        const QString spec = preset_->itemData(index).toString();
        if (!spec.isEmpty()) {
            formatSpec_->setText(spec);
        }
    });
    connect(formatSpec_, &QLineEdit::textChanged, this, &LiveSourcePanel::checkFormatField);

    nominalFs_ = named(new QDoubleSpinBox, "nominalFs",
                       QStringLiteral("Samples per second the board sends [Hz]. With it, the "
                                      "time axis is sample index / rate when frames carry no "
                                      "time stamp; 0 = unknown (time of arrival is used)."));
    nominalFs_->setRange(0.0, kMaxNominalFsHz);
    nominalFs_->setDecimals(3);
    nominalFs_->setSuffix(QStringLiteral(" Hz"));
    nominalFs_->setSpecialValueText(QStringLiteral("unknown"));
    form->addRow(QStringLiteral("Sample rate [Hz]"), nominalFs_);
}

void LiveSourcePanel::buildReplayFields(QFormLayout* form) {
    auto* fileRow = new QHBoxLayout;
    replayFile_ = named(new QLineEdit, "replayFile",
                        QStringLiteral("A raw byte capture (.bin, decoded with the frame format "
                                       "above) or a recording (.csv, .mat)"));
    browseReplayFile_ = named(new QPushButton(QStringLiteral("...")), "browseReplayFile",
                              QStringLiteral("Choose the file to replay"));
    fileRow->addWidget(replayFile_, 1);
    fileRow->addWidget(browseReplayFile_);
    form->addRow(QStringLiteral("File"), fileRow);
    connect(browseReplayFile_, &QPushButton::clicked, this, [this] {
        const QString file = QFileDialog::getOpenFileName(
            this, QStringLiteral("Replay file"), replayFile_->text(),
            QStringLiteral("Recordings and captures (*.bin *.csv *.tsv *.txt *.mat);;All files "
                           "(*)"));
        if (!file.isEmpty()) {
            replayFile_->setText(file);
        }
    });

    speed_ = named(new QDoubleSpinBox, "speed",
                   QStringLiteral("Playback speed [x real time]: 1 = as recorded, 10 = ten "
                                  "times faster; 0 = as fast as the program takes it"));
    speed_->setRange(0.0, kMaxReplaySpeed);
    speed_->setDecimals(2);
    speed_->setValue(1.0);
    speed_->setSuffix(QStringLiteral(" x"));
    speed_->setSpecialValueText(QStringLiteral("as fast as possible"));
    form->addRow(QStringLiteral("Speed [x real time]"), speed_);
}

LiveSourcePanel::Mode LiveSourcePanel::mode() const {
    return serialMode_->isChecked() ? Mode::Serial : Mode::Replay;
}

void LiveSourcePanel::setMode(Mode mode) {
    (mode == Mode::Serial ? serialMode_ : replayMode_)->setChecked(true);
}

QString LiveSourcePanel::chosenPortName() const {
    const int index = port_->findText(port_->currentText());
    if (index >= 0 && !port_->itemData(index).toString().isEmpty()) {
        return port_->itemData(index).toString();
    }
    return port_->currentText().trimmed();
}

SerialSettings LiveSourcePanel::serialSettings() const {
    SerialSettings settings;
    settings.portName = chosenPortName();
    if (settings.portName.isEmpty()) {
        throw std::invalid_argument("port: choose a serial port or type a device path");
    }
    bool ok = false;
    settings.baudRateBd = baud_->currentText().toInt(&ok);
    if (!ok || settings.baudRateBd <= 0) {
        throw std::invalid_argument("baud rate: '" + baud_->currentText().toStdString() +
                                    "' is not a positive whole number of Bd");
    }
    settings.dataBits = currentData<QSerialPort::DataBits>(dataBits_);
    settings.parity = currentData<QSerialPort::Parity>(parity_);
    settings.stopBits = currentData<QSerialPort::StopBits>(stopBits_);
    settings.flowControl = currentData<QSerialPort::FlowControl>(flowControl_);
    try {
        settings.frameFormat = FrameFormat::parse(formatSpec_->text().toStdString());
    } catch (const FrameFormatError& error) {
        throw FrameFormatError(std::string("frame format: ") + error.what());
    }
    settings.nominalFsHz = nominalFs_->value();
    settings.autoReconnect = reconnect_->isChecked();
    if (record_->isChecked()) {
        settings.recordFolder = recordFolder_->text().trimmed();
        if (settings.recordFolder.isEmpty()) {
            throw std::invalid_argument("recording: choose a folder to record into");
        }
    }
    return settings;
}

ReplaySettings LiveSourcePanel::replaySettings() const {
    ReplaySettings settings;
    settings.filePath = replayFile_->text().trimmed();
    if (settings.filePath.isEmpty()) {
        throw std::invalid_argument("replay: choose a file to replay");
    }
    try {
        settings.frameFormat = FrameFormat::parse(formatSpec_->text().toStdString());
    } catch (const FrameFormatError& error) {
        // Only raw captures need the format; a recording replays whatever the field says.
        if (!looksLikeRecordingFile(settings.filePath)) {
            throw FrameFormatError(std::string("frame format: ") + error.what());
        }
    }
    settings.nominalFsHz = nominalFs_->value();
    settings.speed = speed_->value();
    return settings;
}

void LiveSourcePanel::setSerialSettings(const SerialSettings& settings) {
    setMode(Mode::Serial);
    setPortFields(settings);
    formatSpec_->setText(QString::fromStdString(settings.frameFormat.spec()));
    record_->setChecked(!settings.recordFolder.isEmpty());
}

void LiveSourcePanel::setPortFields(const SerialSettings& settings) {
    const int portIndex = port_->findData(settings.portName);
    if (portIndex >= 0) {
        port_->setCurrentIndex(portIndex);
    } else {
        port_->setCurrentText(settings.portName);
    }
    baud_->setCurrentText(settings.baudRateBd > 0 ? QString::number(settings.baudRateBd)
                                                  : QString());
    selectData(dataBits_, settings.dataBits);
    selectData(parity_, settings.parity);
    selectData(stopBits_, settings.stopBits);
    selectData(flowControl_, settings.flowControl);
    nominalFs_->setValue(settings.nominalFsHz);
    reconnect_->setChecked(settings.autoReconnect);
    if (!settings.recordFolder.isEmpty()) {
        recordFolder_->setText(settings.recordFolder);
    }
}

LiveSourcePanel::Fields LiveSourcePanel::fields() const {
    Fields fields;
    fields.mode = mode();
    fields.serial.portName = chosenPortName();
    fields.serial.baudRateBd = baud_->currentText().toInt();
    fields.serial.dataBits = currentData<QSerialPort::DataBits>(dataBits_);
    fields.serial.parity = currentData<QSerialPort::Parity>(parity_);
    fields.serial.stopBits = currentData<QSerialPort::StopBits>(stopBits_);
    fields.serial.flowControl = currentData<QSerialPort::FlowControl>(flowControl_);
    fields.serial.nominalFsHz = nominalFs_->value();
    fields.serial.autoReconnect = reconnect_->isChecked();
    fields.serial.recordFolder = recordFolder_->text().trimmed();
    fields.record = record_->isChecked();
    fields.frameFormatSpec = formatSpec_->text();
    fields.replayFile = replayFile_->text().trimmed();
    fields.replaySpeed = speed_->value();
    return fields;
}

void LiveSourcePanel::setFields(const Fields& fields) {
    setPortFields(fields.serial);
    recordFolder_->setText(fields.serial.recordFolder);
    record_->setChecked(fields.record);
    formatSpec_->setText(fields.frameFormatSpec);
    replayFile_->setText(fields.replayFile);
    speed_->setValue(fields.replaySpeed);
    setMode(fields.mode);
}

void LiveSourcePanel::setReplaySettings(const ReplaySettings& settings) {
    setMode(Mode::Replay);
    replayFile_->setText(settings.filePath);
    if (settings.frameFormat.gyroCount > 0) {
        formatSpec_->setText(QString::fromStdString(settings.frameFormat.spec()));
    }
    nominalFs_->setValue(settings.nominalFsHz);
    speed_->setValue(settings.speed);
}

void LiveSourcePanel::refreshPorts() {
    const QString chosen = chosenPortName();
    port_->clear();
    for (const SerialPortEntry& entry : listSerialPorts()) {
        const QString label = entry.description.isEmpty()
                                  ? entry.portName
                                  : entry.portName + QStringLiteral(" - ") + entry.description;
        port_->addItem(label, entry.portName);
        port_->setItemData(port_->count() - 1, entry.systemPath, Qt::ToolTipRole);
    }
    const int index = port_->findData(chosen);
    if (index >= 0) {
        port_->setCurrentIndex(index);
    } else {
        port_->setCurrentText(chosen);
    }
}

void LiveSourcePanel::checkFormatField() {
    try {
        const FrameFormat format = FrameFormat::parse(formatSpec_->text().toStdString());
        QString text = QStringLiteral("%1 gyros").arg(format.gyroCount);
        if (format.encoding == FrameEncoding::Binary) {
            text += QStringLiteral(", %1 bytes per frame").arg(format.binaryFrameBytes());
        }
        formatCheck_->setText(text);
        formatCheck_->setStyleSheet(QString());
    } catch (const FrameFormatError& error) {
        formatCheck_->setText(QString::fromStdString(error.what()));
        formatCheck_->setStyleSheet(QStringLiteral("color: #c62828"));
    }
}

void LiveSourcePanel::updateEnabled() {
    const bool connected = source_ != nullptr;
    const bool serial = mode() == Mode::Serial;
    for (QWidget* widget :
         std::initializer_list<QWidget*>{port_, refresh_, baud_, dataBits_, parity_, stopBits_,
                                         flowControl_, reconnect_, record_}) {
        widget->setEnabled(serial && !connected);
    }
    recordFolder_->setEnabled(serial && !connected && record_->isChecked());
    browseRecordFolder_->setEnabled(recordFolder_->isEnabled());
    for (QWidget* widget :
         std::initializer_list<QWidget*>{replayFile_, browseReplayFile_, speed_}) {
        widget->setEnabled(!serial && !connected);
    }
    for (QWidget* widget : std::initializer_list<QWidget*>{preset_, formatSpec_, nominalFs_,
                                                           serialMode_, replayMode_}) {
        widget->setEnabled(!connected);
    }
    connect_->setEnabled(!connected);
    disconnect_->setEnabled(connected);
}

void LiveSourcePanel::connectSource() {
    if (source_) {
        return;
    }
    std::shared_ptr<LiveSource> source;
    try {
        if (mode() == Mode::Serial) {
            source = std::make_shared<SerialLiveSource>(serialSettings());
        } else {
            source = std::make_shared<ReplayLiveSource>(replaySettings());
        }
    } catch (const std::exception& error) {
        showState(LiveSource::State::Failed, QString::fromStdString(error.what()));
        return;
    }
    source_ = source;
    connect(source_.get(), &LiveSource::stateChanged, this, &LiveSourcePanel::showState);
    updateEnabled();
    Q_EMIT sourceConnected(source_);
    source_->start();
    counterTimer_.start();
}

void LiveSourcePanel::disconnectSource() {
    if (!source_) {
        return;
    }
    counterTimer_.stop();
    source_->stop();
    showCounters();
    source_->disconnect(this);
    showState(source_->state(), source_->stateMessage());
    source_.reset();
    updateEnabled();
    Q_EMIT sourceDisconnected();
}

void LiveSourcePanel::showCounters() {
    if (!source_) {
        return;
    }
    const LiveCounters counters = source_->counters();
    const QLocale locale;
    counters_->setText(QStringLiteral("frames %1, bad %2, checksum failures %3, dropped "
                                      "samples %4, bytes %5")
                           .arg(locale.toString(static_cast<qulonglong>(counters.frames)),
                                locale.toString(static_cast<qulonglong>(counters.badFrames)),
                                locale.toString(static_cast<qulonglong>(counters.checksumFailures)),
                                locale.toString(static_cast<qulonglong>(counters.droppedSamples)),
                                locale.toString(static_cast<qulonglong>(counters.bytes))));
    showStatus();
}

void LiveSourcePanel::showState(LiveSource::State state, const QString& message) {
    stateText_ =
        stateName(state) + (message.isEmpty() ? QString() : QStringLiteral(": ") + message);
    stateIsProblem_ =
        state == LiveSource::State::Failed || state == LiveSource::State::Reconnecting;
    showStatus();
}

void LiveSourcePanel::showStatus() {
    // A stopped stream or a new segment is said under the state, from the source's own
    // bookkeeping (read here on the counters' timer, so "no data for N s" counts up).
    const QString notes = source_ ? liveStreamNotes(source_->activity(), source_->state(),
                                                    stateText_, LiveActivity::Clock::now())
                                  : QString();
    status_->setText(notes.isEmpty() ? stateText_ : stateText_ + QStringLiteral("\n") + notes);
    const QString style = stateIsProblem_ || notes.contains(QStringLiteral("no data"))
                              ? QStringLiteral("color: #c62828")
                              : QString();
    if (status_->styleSheet() != style) { // 4 times a second: no re-polish for nothing
        status_->setStyleSheet(style);
    }
}

} // namespace vgyro::ui
