// The q_omega spin box typed into as a user types: select the text, type, press Enter.
#include "ui/panels/log_spin_box.hpp"

#include <QLineEdit>
#include <QSignalSpy>
#include <QtTest>

using vgyro::ui::LogSpinBox;

namespace {

// The q_omega box as the filter panel makes it: 1e-3 .. 1e12 deg/h.
struct QOmegaBox {
    QOmegaBox() {
        box.setSuffix(QStringLiteral(" deg/h"));
        box.setValue(1e4);
        box.show();
        box.setFocus();
    }
    void typeAndEnter(const QString& text) {
        box.selectAll();
        QTest::keyClicks(&box, text);
        QTest::keyClick(&box, Qt::Key_Return);
    }
    LogSpinBox box{1e-3, 1e12};
};

} // namespace

class LogSpinBoxTest : public QObject {
    Q_OBJECT

private slots:
    void typedNumbersAreTakenAsTyped_data() {
        QTest::addColumn<QString>("typed");
        QTest::addColumn<double>("expected");
        QTest::newRow("1e5") << QStringLiteral("1e5") << 1e5;
        QTest::newRow("1e5 deg/h") << QStringLiteral("1e5 deg/h") << 1e5;
        QTest::newRow("100000") << QStringLiteral("100000") << 1e5;
        QTest::newRow("2.5e3") << QStringLiteral("2.5e3") << 2.5e3;
        QTest::newRow("exact 123456.7") << QStringLiteral("123456.7") << 123456.7;
        QTest::newRow("smallest") << QStringLiteral("0.001") << 1e-3;
    }
    void typedNumbersAreTakenAsTyped() {
        QFETCH(QString, typed);
        QFETCH(double, expected);
        QOmegaBox q;
        QSignalSpy changes(&q.box, &QDoubleSpinBox::valueChanged);
        q.typeAndEnter(typed);
        QCOMPARE(q.box.value(), expected);
        QCOMPARE(changes.count(), 1);
        QVERIFY(q.box.inputProblem().isEmpty());
        QVERIFY(q.box.text().endsWith(QStringLiteral(" deg/h")));
    }

    void aBadTextStaysMarkedWithItsReason_data() {
        QTest::addColumn<QString>("typed");
        QTest::newRow("letters") << QStringLiteral("abc");
        QTest::newRow("half a number") << QStringLiteral("1e");
        QTest::newRow("below the range") << QStringLiteral("1e-5");
        QTest::newRow("above the range") << QStringLiteral("1e13");
    }
    void aBadTextStaysMarkedWithItsReason() {
        QFETCH(QString, typed);
        QOmegaBox q;
        QSignalSpy changes(&q.box, &QDoubleSpinBox::valueChanged);
        QSignalSpy refusals(&q.box, &LogSpinBox::inputRefused);
        const QColor normalBase = q.box.findChild<QLineEdit*>()->palette().color(QPalette::Base);
        q.typeAndEnter(typed);
        QCOMPARE(q.box.value(), 1e4);
        QCOMPARE(changes.count(), 0);
        QCOMPARE(refusals.count(), 1);
        // The text stays for the user to fix, the box is marked and says why.
        QVERIFY2(q.box.text().startsWith(typed), qPrintable(q.box.text()));
        QVERIFY(q.box.findChild<QLineEdit*>()->palette().color(QPalette::Base) != normalBase);
        QVERIFY2(q.box.inputProblem().contains(QStringLiteral("'%1").arg(typed)),
                 qPrintable(q.box.inputProblem()));
        QVERIFY(q.box.inputProblem().contains(QStringLiteral("0.001")));
        QVERIFY(q.box.inputProblem().contains(QStringLiteral("1e+12")));
        QCOMPARE(q.box.toolTip(), q.box.inputProblem());
        // Fixing it takes the value and clears the mark.
        q.typeAndEnter(QStringLiteral("2e4"));
        QCOMPARE(q.box.value(), 2e4);
        QVERIFY(q.box.inputProblem().isEmpty());
        QCOMPARE(q.box.findChild<QLineEdit*>()->palette().color(QPalette::Base), normalBase);
    }

    void arrowsStepATenthOfADecade() {
        QOmegaBox q;
        for (int i = 0; i < 10; ++i) {
            QTest::keyClick(&q.box, Qt::Key_Up);
        }
        QCOMPARE(q.box.value(), 1e5);
    }
};

QTEST_MAIN(LogSpinBoxTest)
#include "log_spin_box_test.moc"
