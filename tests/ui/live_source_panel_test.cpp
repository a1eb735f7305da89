// LiveSourcePanel: the fields produce the settings they show, bad fields are named, and
// Connect hands over a started source whose state and counters the panel then shows.

#include "core/io/csv_writer.hpp"
#include "ui/live/live_source_panel.hpp"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

using vgyro::ui::LiveSource;
using vgyro::ui::LiveSourcePanel;
using vgyro::ui::ReplaySettings;
using vgyro::ui::SerialSettings;

namespace {

template <typename Widget> Widget* field(LiveSourcePanel& panel, const char* name) {
    auto* widget = panel.findChild<Widget*>(QString::fromLatin1(name));
    if (widget == nullptr) {
        qFatal("panel has no field %s", name);
    }
    return widget;
}

void chooseData(QComboBox* combo, const QVariant& value) {
    combo->setCurrentIndex(combo->findData(value));
}

// The text of the form label in front of a field.
QString labelOf(LiveSourcePanel& panel, QWidget* fieldWidget) {
    for (QFormLayout* form : panel.findChildren<QFormLayout*>()) {
        for (int row = 0; row < form->rowCount(); ++row) {
            QLayoutItem* item = form->itemAt(row, QFormLayout::FieldRole);
            const bool holds =
                item != nullptr &&
                (item->widget() == fieldWidget ||
                 (item->layout() != nullptr && item->layout()->indexOf(fieldWidget) >= 0));
            QLayoutItem* label = form->itemAt(row, QFormLayout::LabelRole);
            if (holds && label != nullptr) {
                if (auto* text = qobject_cast<QLabel*>(label->widget())) {
                    return text->text();
                }
            }
        }
    }
    return {};
}

} // namespace

class LiveSourcePanelTest : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void reconnectingIsOnByDefault() {
        LiveSourcePanel panel;
        QVERIFY(field<QCheckBox>(panel, "reconnect")->isChecked());
        field<QComboBox>(panel, "port")->setCurrentText(QStringLiteral("/dev/pts/77"));
        field<QLineEdit>(panel, "formatSpec")->setText(QStringLiteral("ascii:gyros=2"));
        QVERIFY(panel.serialSettings().autoReconnect);
    }

    void fieldsProduceTheSerialSettings() {
        LiveSourcePanel panel;
        QTemporaryDir dir;
        field<QComboBox>(panel, "port")->setCurrentText(QStringLiteral("/dev/pts/77"));
        field<QComboBox>(panel, "baud")->setCurrentText(QStringLiteral("921600"));
        chooseData(field<QComboBox>(panel, "dataBits"), QVariant::fromValue(QSerialPort::Data7));
        chooseData(field<QComboBox>(panel, "parity"), QVariant::fromValue(QSerialPort::EvenParity));
        chooseData(field<QComboBox>(panel, "stopBits"), QVariant::fromValue(QSerialPort::TwoStop));
        chooseData(field<QComboBox>(panel, "flowControl"),
                   QVariant::fromValue(QSerialPort::HardwareControl));
        field<QCheckBox>(panel, "reconnect")->setChecked(false); // turned off
        // Picking a preset fills the spec field.
        auto* preset = field<QComboBox>(panel, "formatPreset");
        const int binaryPreset = 3;
        preset->setCurrentIndex(binaryPreset);
        Q_EMIT preset->activated(binaryPreset);
        field<QDoubleSpinBox>(panel, "nominalFs")->setValue(1000.0);
        field<QCheckBox>(panel, "record")->setChecked(true);
        field<QLineEdit>(panel, "recordFolder")->setText(dir.path());

        SerialSettings expected;
        expected.portName = QStringLiteral("/dev/pts/77");
        expected.baudRateBd = 921600;
        expected.dataBits = QSerialPort::Data7;
        expected.parity = QSerialPort::EvenParity;
        expected.stopBits = QSerialPort::TwoStop;
        expected.flowControl = QSerialPort::HardwareControl;
        expected.frameFormat = vgyro::FrameFormat::parse(
            "binary:gyros=6,type=int16,order=le,sync=AA55,counter=16,checksum=crc16,scale=0.01");
        expected.nominalFsHz = 1000.0;
        expected.autoReconnect = false;
        expected.recordFolder = dir.path();
        QCOMPARE(field<QLineEdit>(panel, "formatSpec")->text(),
                 LiveSourcePanel::formatPresets()[binaryPreset - 1].spec);
        QVERIFY(panel.serialSettings() == expected);

        // And back: a saved session fills the same fields.
        LiveSourcePanel restored;
        restored.setSerialSettings(expected);
        QVERIFY(restored.serialSettings() == expected);
        QCOMPARE(restored.mode(), LiveSourcePanel::Mode::Serial);
    }

    void fieldsProduceTheReplaySettings() {
        LiveSourcePanel panel;
        field<QRadioButton>(panel, "replayMode")->setChecked(true);
        field<QLineEdit>(panel, "replayFile")->setText(QStringLiteral("/data/run7.bin"));
        field<QLineEdit>(panel, "formatSpec")->setText(QStringLiteral("ascii:gyros=3,sep=tab"));
        field<QDoubleSpinBox>(panel, "nominalFs")->setValue(250.0);
        field<QDoubleSpinBox>(panel, "speed")->setValue(8.0);
        QCOMPARE(panel.mode(), LiveSourcePanel::Mode::Replay);
        ReplaySettings expected;
        expected.filePath = QStringLiteral("/data/run7.bin");
        expected.frameFormat = vgyro::FrameFormat::parse("ascii:gyros=3,sep=tab");
        expected.nominalFsHz = 250.0;
        expected.speed = 8.0;
        QVERIFY(panel.replaySettings() == expected);
        // 0 is "as fast as possible", shown in words.
        field<QDoubleSpinBox>(panel, "speed")->setValue(0.0);
        QCOMPARE(field<QDoubleSpinBox>(panel, "speed")->text(),
                 QStringLiteral("as fast as possible"));
        QCOMPARE(panel.replaySettings().speed, 0.0);
        // Serial fields are off in replay mode.
        QVERIFY(!field<QComboBox>(panel, "port")->isEnabled());
        QVERIFY(field<QLineEdit>(panel, "replayFile")->isEnabled());
    }

    void badFieldsAreNamed() {
        LiveSourcePanel panel;
        field<QComboBox>(panel, "port")->setCurrentText(QString());
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, (void)panel.serialSettings());
        try {
            (void)panel.serialSettings();
        } catch (const std::invalid_argument& error) {
            QVERIFY(QString::fromStdString(error.what()).startsWith(QStringLiteral("port:")));
        }
        field<QComboBox>(panel, "port")->setCurrentText(QStringLiteral("ttyUSB0"));
        field<QLineEdit>(panel, "formatSpec")->setText(QStringLiteral("binary:gyros=0"));
        try {
            (void)panel.serialSettings();
            QFAIL("a bad spec was accepted");
        } catch (const vgyro::FrameFormatError& error) {
            QVERIFY(
                QString::fromStdString(error.what()).startsWith(QStringLiteral("frame format:")));
        }
        // The check line under the spec says what is wrong while typing.
        try {
            (void)vgyro::FrameFormat::parse("binary:gyros=0");
        } catch (const vgyro::FrameFormatError& error) {
            QCOMPARE(field<QLabel>(panel, "formatCheck")->text(),
                     QString::fromStdString(error.what()));
        }
        field<QLineEdit>(panel, "formatSpec")->setText(QStringLiteral("ascii:gyros=2"));
        QCOMPARE(field<QLabel>(panel, "formatCheck")->text(), QStringLiteral("2 gyros"));
        field<QComboBox>(panel, "baud")->setCurrentText(QStringLiteral("0"));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, (void)panel.serialSettings());
    }

    void everyPresetParses() {
        for (const LiveSourcePanel::FormatPreset& preset : LiveSourcePanel::formatPresets()) {
            const auto format = vgyro::FrameFormat::parse(preset.spec.toStdString());
            QVERIFY(preset.label.contains(QString::number(format.gyroCount)));
        }
    }

    void fieldsHaveUnitsAndTooltips() {
        LiveSourcePanel panel;
        QVERIFY(labelOf(panel, field<QComboBox>(panel, "baud")).contains(QStringLiteral("[Bd]")));
        QVERIFY(labelOf(panel, field<QDoubleSpinBox>(panel, "nominalFs"))
                    .contains(QStringLiteral("[Hz]")));
        QVERIFY(labelOf(panel, field<QDoubleSpinBox>(panel, "speed"))
                    .contains(QStringLiteral("[x real time]")));
        for (QWidget* widget : panel.findChildren<QWidget*>()) {
            if (!widget->objectName().isEmpty() && !widget->objectName().startsWith("qt_")) {
                QVERIFY2(!widget->toolTip().isEmpty(), qPrintable(widget->objectName()));
            }
        }
    }

    void connectHandsOverAStartedSourceAndShowsItsCounters() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("short.csv"));
        vgyro::Recording recording;
        recording.fsHz = 100.0;
        recording.timeS = vgyro::Recording::uniformTimeS(100, 100.0);
        recording.ratesDps = Eigen::MatrixXd::Constant(2, 100, 1.5);
        vgyro::writeRecordingCsv(path.toStdString(), recording, {});

        LiveSourcePanel panel;
        panel.setReplaySettings(ReplaySettings{path, ReplaySettings::FileKind::Auto, {}, 0.0, 0.0});
        QSignalSpy connected(&panel, &LiveSourcePanel::sourceConnected);
        QSignalSpy disconnected(&panel, &LiveSourcePanel::sourceDisconnected);
        QTest::mouseClick(field<QPushButton>(panel, "connect"), Qt::LeftButton);
        QCOMPARE(connected.size(), 1);
        const auto source = connected.front().front().value<std::shared_ptr<LiveSource>>();
        QVERIFY(source != nullptr);
        QCOMPARE(panel.source(), source);
        QVERIFY(!field<QPushButton>(panel, "connect")->isEnabled());
        QTRY_COMPARE_WITH_TIMEOUT(source->state(), LiveSource::State::Finished, 5000);
        QTRY_VERIFY_WITH_TIMEOUT(
            field<QLabel>(panel, "counters")->text().contains(QStringLiteral("frames 100,")), 5000);
        QVERIFY(field<QLabel>(panel, "status")->text().startsWith(QStringLiteral("finished")));
        QTest::mouseClick(field<QPushButton>(panel, "disconnect"), Qt::LeftButton);
        QCOMPARE(disconnected.size(), 1);
        QCOMPARE(panel.source(), nullptr);
        QVERIFY(field<QPushButton>(panel, "connect")->isEnabled());
    }

    void aBadFieldStopsConnectWithAMessage() {
        LiveSourcePanel panel;
        field<QComboBox>(panel, "port")->setCurrentText(QStringLiteral("ttyUSB0"));
        field<QLineEdit>(panel, "formatSpec")->setText(QStringLiteral("nonsense"));
        QSignalSpy connected(&panel, &LiveSourcePanel::sourceConnected);
        QTest::mouseClick(field<QPushButton>(panel, "connect"), Qt::LeftButton);
        QCOMPARE(connected.size(), 0);
        QVERIFY(field<QLabel>(panel, "status")->text().contains(QStringLiteral("frame format:")));
        QVERIFY(field<QPushButton>(panel, "connect")->isEnabled());
    }
};

QTEST_MAIN(LiveSourcePanelTest)
#include "live_source_panel_test.moc"
