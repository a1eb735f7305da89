#pragma once
// What a serial live source needs to know: the port and its framing, the frame format of
// the stream, and what to do on an unplug; plus the port list and plain-word error texts.

#include "core/stream/frame_format.hpp"

#include <QList>
#include <QSerialPort>
#include <QString>

namespace vgyro::ui {

struct SerialSettings {
    QString portName; // "ttyUSB0", "COM3" or a device path ("/dev/pts/4")
    qint32 baudRateBd = 115200;
    QSerialPort::DataBits dataBits = QSerialPort::Data8;
    QSerialPort::Parity parity = QSerialPort::NoParity;
    QSerialPort::StopBits stopBits = QSerialPort::OneStop;
    QSerialPort::FlowControl flowControl = QSerialPort::NoFlowControl;
    FrameFormat frameFormat;
    // Samples per second the board sends; > 0 makes sample index / fs the time axis when
    // the frames carry no time field; 0 = unknown (arrival time is used).
    double nominalFsHz = 0.0;
    // After an unplug, look for the device again (by serial number when it has one, else
    // by port name) and carry on in a new segment; on by default, as a loose cable should
    // not end a live session (vgyro-cli record --port does the same).
    bool autoReconnect = true;
    // Record raw bytes and samples into this folder; empty = no recording.
    QString recordFolder;

    bool operator==(const SerialSettings&) const = default;
};

// One entry of the port list.
struct SerialPortEntry {
    QString portName;     // what SerialSettings::portName takes
    QString systemPath;   // "/dev/ttyUSB0"
    QString description;  // "FT232R USB UART - FTDI (serial A12345)"
    QString serialNumber; // empty when the device reports none
};

// The ports present now (QSerialPortInfo::availablePorts), sorted by name.
QList<SerialPortEntry> listSerialPorts();

// The serial number of the device behind portName; empty when it has none or is absent.
QString serialNumberOf(const QString& portName);
// The port name of the device with this serial number; empty when it is not present.
QString portWithSerialNumber(const QString& serialNumber);

// The reason an open of portName failed, in plain words: "port /dev/ttyUSB0 is busy:
// another program has it open", "no permission to open ...: add yourself to the 'dialout'
// group", "port ... does not exist (unplugged?)", ...
QString describeOpenError(const QString& portName, QSerialPort::SerialPortError error,
                          const QString& systemText);
// Errors while running: "device ... is gone (unplugged?): ...", ...
QString describeRunError(const QString& portName, QSerialPort::SerialPortError error,
                         const QString& systemText);

// "8N1", "7E2", ... for labels and file headers.
QString framingText(const SerialSettings& settings);

} // namespace vgyro::ui
