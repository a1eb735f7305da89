#include "ui/live/serial_settings.hpp"

#include <QFileInfo>
#include <QSerialPortInfo>
#include <algorithm>
#include <unistd.h>

namespace vgyro::ui {
namespace {

QString systemPathOf(const QString& portName) {
    return portName.startsWith(QLatin1Char('/')) ? portName : QStringLiteral("/dev/") + portName;
}

// QSerialPort reports both a busy port and a missing permission as PermissionError;
// the file's access rights tell them apart.
bool mayOpenReadWrite(const QString& portName) {
    return ::access(QFile::encodeName(systemPathOf(portName)).constData(), R_OK | W_OK) == 0;
}

} // namespace

QList<SerialPortEntry> listSerialPorts() {
    QList<SerialPortEntry> entries;
    for (const QSerialPortInfo& info : QSerialPortInfo::availablePorts()) {
        SerialPortEntry entry;
        entry.portName = info.portName();
        entry.systemPath = info.systemLocation();
        entry.serialNumber = info.serialNumber();
        QStringList parts;
        for (const QString& part : {info.description(), info.manufacturer()}) {
            if (!part.isEmpty()) {
                parts << part;
            }
        }
        entry.description = parts.join(QStringLiteral(" - "));
        if (!entry.serialNumber.isEmpty()) {
            entry.description += QStringLiteral(" (serial %1)").arg(entry.serialNumber);
        }
        entries << entry;
    }
    std::sort(
        entries.begin(), entries.end(),
        [](const SerialPortEntry& a, const SerialPortEntry& b) { return a.portName < b.portName; });
    return entries;
}

QString serialNumberOf(const QString& portName) {
    const QString path = systemPathOf(portName);
    for (const QSerialPortInfo& info : QSerialPortInfo::availablePorts()) {
        if (info.systemLocation() == path || info.portName() == portName) {
            return info.serialNumber();
        }
    }
    return {};
}

QString portWithSerialNumber(const QString& serialNumber) {
    if (serialNumber.isEmpty()) {
        return {};
    }
    for (const QSerialPortInfo& info : QSerialPortInfo::availablePorts()) {
        if (info.serialNumber() == serialNumber) {
            return info.portName();
        }
    }
    return {};
}

QString describeOpenError(const QString& portName, QSerialPort::SerialPortError error,
                          const QString& systemText) {
    const QString path = systemPathOf(portName);
    switch (error) {
    case QSerialPort::DeviceNotFoundError:
        return QStringLiteral("port %1 does not exist (unplugged, or a different name?)").arg(path);
    case QSerialPort::PermissionError:
        if (!QFileInfo::exists(path)) {
            return QStringLiteral("port %1 does not exist (unplugged?)").arg(path);
        }
        if (!mayOpenReadWrite(portName)) {
            return QStringLiteral("no permission to open %1: add yourself to the group that "
                                  "owns it (usually 'dialout') and log in again")
                .arg(path);
        }
        return QStringLiteral("port %1 is busy: another program has it open (%2)")
            .arg(path, systemText);
    case QSerialPort::UnsupportedOperationError:
        return QStringLiteral("port %1 does not support these settings (%2)").arg(path, systemText);
    default:
        return QStringLiteral("cannot open %1: %2").arg(path, systemText);
    }
}

QString describeRunError(const QString& portName, QSerialPort::SerialPortError error,
                         const QString& systemText) {
    const QString path = systemPathOf(portName);
    switch (error) {
    case QSerialPort::ResourceError:
        return QStringLiteral("device %1 is gone (unplugged?): %2").arg(path, systemText);
    case QSerialPort::ReadError:
        // A hang-up reads as end of file, whose system text ("Success") would confuse.
        return QStringLiteral("device %1 is gone (reading failed; unplugged?)").arg(path);
    default:
        return QStringLiteral("port %1: %2").arg(path, systemText);
    }
}

QString framingText(const SerialSettings& settings) {
    QChar parity = QLatin1Char('N');
    switch (settings.parity) {
    case QSerialPort::EvenParity:
        parity = QLatin1Char('E');
        break;
    case QSerialPort::OddParity:
        parity = QLatin1Char('O');
        break;
    case QSerialPort::SpaceParity:
        parity = QLatin1Char('S');
        break;
    case QSerialPort::MarkParity:
        parity = QLatin1Char('M');
        break;
    default:
        break;
    }
    const QString stop = settings.stopBits == QSerialPort::OneAndHalfStop
                             ? QStringLiteral("1.5")
                             : QString::number(static_cast<int>(settings.stopBits));
    return QString::number(static_cast<int>(settings.dataBits)) + parity + stop;
}

} // namespace vgyro::ui
