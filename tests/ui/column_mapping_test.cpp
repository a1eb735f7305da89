// The column-mapping dialog driven offscreen as a user would: the preview of a file's first
// rows, roles chosen per column and the channels they load, the mapping remembered for a
// second file with the same header, a bad mapping's line:column error, sessions that keep
// the mapping, and .mat variables.

#include "core/io/mat_file.hpp"
#include "ui/main_window.hpp"
#include "ui/session/session.hpp"
#include "ui/source/column_mapping_dialog.hpp"
#include "ui/source/file_layout.hpp"
#include "ui/source/mapping_json.hpp"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTableView>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>

using namespace vgyro;
using namespace vgyro::ui;

namespace {

constexpr int kTimeoutMs = 60000;
constexpr double kScaleDpsPerCount = 0.01;
constexpr double kOffsetDps = -1.0;
constexpr double kFsHz = 50.0;
const char* const kHeader = "sample;counts1;counts2;counts3;table_dps;label";

// Raw counts of gyro g (0-based) at sample k, as the file holds them.
double countsAt(int k, int g, int base) {
    return base + 100.0 * k + g + 1;
}

// A semicolon file with a comment line, the header, then rows: sample number, three gyros in
// raw counts, the turntable rate [deg/s] and a text column. Line 3 is the first data row.
QString writeCountsFile(const QString& path, int rows, int base, int badLine = 0) {
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly)) {
        return {};
    }
    file.write("# logger v2, raw ADC counts\n");
    file.write(QByteArray(kHeader) + '\n');
    for (int k = 0; k < rows; ++k) {
        const int line = k + 3;
        file.write(QStringLiteral("%1;%2;%3;%4;%5;%6\n")
                       .arg(k)
                       .arg(countsAt(k, 0, base))
                       .arg(line == badLine ? QStringLiteral("n/a")
                                            : QString::number(countsAt(k, 1, base)))
                       .arg(countsAt(k, 2, base))
                       .arg(0.5 * k)
                       .arg(QStringLiteral("ok"))
                       .toUtf8());
    }
    return path;
}

void setRole(ColumnMappingDialog& dialog, int column, ColumnRole role) {
    dialog.roleBox(column)->setCurrentText(QString::fromLatin1(columnRoleLabel(role)));
}

// The mapping a user gives the counts file: no time column (fs 50 Hz), gyros in columns 2-4,
// the turntable as reference, calibration counts -> deg/s.
void mapCountsFile(ColumnMappingDialog& dialog) {
    dialog.findChild<QDoubleSpinBox*>(QStringLiteral("fsHz"))->setValue(kFsHz);
    dialog.findChild<QLineEdit*>(QStringLiteral("scale"))->setText(QStringLiteral("0.01"));
    dialog.findChild<QLineEdit*>(QStringLiteral("offset"))->setText(QStringLiteral("-1"));
    setRole(dialog, 0, ColumnRole::Ignore);
    setRole(dialog, 4, ColumnRole::Reference);
    setRole(dialog, 5, ColumnRole::Ignore);
}

QPushButton* okButton(ColumnMappingDialog& dialog) {
    return dialog.findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok);
}

ColumnMappingDialog* openDialog(MainWindow& window) {
    ColumnMappingDialog* dialog = nullptr;
    [&] { QTRY_VERIFY((dialog = window.findChild<ColumnMappingDialog*>()) != nullptr); }();
    return dialog;
}

// The recording's values against the file's: calibrated counts and the reference column.
void verifyCountsRecording(const Recording& recording, int rows, int base) {
    QCOMPARE(recording.gyroCount(), 3);
    QCOMPARE(recording.sampleCount(), static_cast<Eigen::Index>(rows));
    QCOMPARE(recording.fsHz, kFsHz);
    QVERIFY(recording.referenceDps.has_value());
    for (int k = 0; k < rows; ++k) {
        for (int g = 0; g < 3; ++g) {
            const double expected = countsAt(k, g, base) * kScaleDpsPerCount + kOffsetDps;
            QVERIFY2(std::abs(recording.ratesDps(g, k) - expected) < 1e-12,
                     qPrintable(QStringLiteral("gyro %1 sample %2").arg(g).arg(k)));
        }
        QCOMPARE((*recording.referenceDps)(k), 0.5 * k);
        QCOMPARE(recording.timeS(k), k / kFsHz);
    }
}

void waitForSource(MainWindow& window, const QString& path) {
    QTRY_VERIFY_WITH_TIMEOUT(window.source() && window.source()->origin.filePath == path &&
                                 !window.isBusy(),
                             kTimeoutMs);
}

} // namespace

class ColumnMappingTest : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }
    void init() { QSettings().clear(); } // no mapping remembered from an earlier test

    void thePreviewShowsTheFirstRowsOnly() {
        QTemporaryDir dir;
        const QString path = writeCountsFile(dir.filePath(QStringLiteral("a.csv")), 500, 0);
        ColumnMappingDialog dialog(path, detectedMapping(path));
        const QAbstractItemModel& model = *dialog.previewModel();
        QCOMPARE(dialog.columnCount(), 6);
        QCOMPARE(model.rowCount(), 1 + ColumnMappingDialog::kPreviewRows);
        QCOMPARE(model.headerData(1, Qt::Horizontal).toString(), QStringLiteral("2: counts1"));
        QCOMPARE(model.headerData(1, Qt::Vertical).toString(), QStringLiteral("line 3"));
        QCOMPARE(model.data(model.index(1, 0)).toString(), QStringLiteral("0"));
        const int last = ColumnMappingDialog::kPreviewRows - 1;
        QCOMPARE(model.data(model.index(1 + last, 3)).toString(),
                 QString::number(countsAt(last, 2, 0)));
        QCOMPARE(model.data(model.index(1 + last, 5)).toString(), QStringLiteral("ok"));
        // Detection: semicolons, a header, no time- or reference-like name: all gyros.
        const ColumnMapping mapping = dialog.mapping();
        QCOMPARE(mapping.delimiter, Delimiter::Semicolon);
        QVERIFY(mapping.hasHeader);
        QCOMPARE(mapping.roles, std::vector<ColumnRole>(6, ColumnRole::Gyro));
        // ... which the reader refuses without a sample rate.
        QVERIFY2(dialog.problem().contains(QStringLiteral("no time column and no sample rate")),
                 qPrintable(dialog.problem()));
        QVERIFY(!okButton(dialog)->isEnabled());
    }

    void chosenRolesGiveTheOptionsAndTheChannels() {
        QTemporaryDir dir;
        const QString path = writeCountsFile(dir.filePath(QStringLiteral("a.csv")), 300, 0);
        MainWindow window;
        window.show();
        window.openFileAskingMapping(path);
        ColumnMappingDialog* dialog = openDialog(window);
        QVERIFY(dialog);
        mapCountsFile(*dialog);
        QVERIFY2(dialog->problem().isEmpty(), qPrintable(dialog->problem()));
        const CsvReadOptions options = csvReadOptions(dialog->mapping());
        QVERIFY(std::holds_alternative<NoColumn>(options.timeColumn));
        QCOMPARE(std::get<ColumnRef>(options.referenceColumn).index(), 5U);
        QCOMPARE(options.gyroColumns.size(), 3U);
        for (std::size_t g = 0; g < 3; ++g) {
            QCOMPARE(options.gyroColumns[g].index(), g + 2);
        }
        QCOMPARE(options.fsHz, std::optional(kFsHz));
        QCOMPARE(options.scale, std::vector<double>{kScaleDpsPerCount});
        QCOMPARE(options.offset, std::vector<double>{kOffsetDps});

        okButton(*dialog)->click();
        waitForSource(window, path);
        verifyCountsRecording(*window.source()->recording, 300, 0);
        QVERIFY(window.source()->origin.mapping.has_value());
    }

    void theRememberedMappingReadsASecondFileWithTheSameHeader() {
        QTemporaryDir dir;
        const QString first = writeCountsFile(dir.filePath(QStringLiteral("a.csv")), 100, 0);
        const QString second = writeCountsFile(dir.filePath(QStringLiteral("b.csv")), 140, 7000);
        QCOMPARE(fileLayoutKey(first), fileLayoutKey(second));
        MainWindow window;
        window.show();
        window.openFileAskingMapping(first);
        ColumnMappingDialog* dialog = openDialog(window);
        QVERIFY(dialog);
        mapCountsFile(*dialog);
        okButton(*dialog)->click();
        waitForSource(window, first);

        window.openFileAskingMapping(second); // no question this time
        QVERIFY(!window.findChild<ColumnMappingDialog*>());
        waitForSource(window, second);
        verifyCountsRecording(*window.source()->recording, 140, 7000);

        // Another header is another layout: the dialog asks again (a byte order mark is no
        // part of the first name).
        const QString other = dir.filePath(QStringLiteral("c.csv"));
        QFile file(other);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write("\xEF\xBB\xBFtime_s,g1,g2\n0,1,2\n0.1,1,2\n0.2,1,2\n");
        file.close();
        QVERIFY(fileLayoutKey(other) != fileLayoutKey(first));
        window.openFileAskingMapping(other);
        dialog = openDialog(window);
        QVERIFY(dialog);
        QCOMPARE(dialog->mapping().roles,
                 (std::vector{ColumnRole::Time, ColumnRole::Gyro, ColumnRole::Gyro}));
        QCOMPARE(dialog->previewModel()->headerData(0, Qt::Horizontal).toString(),
                 QStringLiteral("1: time_s"));
        QVERIFY2(dialog->problem().isEmpty(), qPrintable(dialog->problem()));
    }

    void aBadMappingShowsLineAndColumnAndLosesNothing() {
        QTemporaryDir dir;
        const QString good = writeCountsFile(dir.filePath(QStringLiteral("a.csv")), 60, 0);
        const QString bad = writeCountsFile(dir.filePath(QStringLiteral("b.csv")), 60, 0, 45);
        MainWindow window;
        window.show();
        window.openFileAskingMapping(good);
        ColumnMappingDialog* dialog = openDialog(window);
        QVERIFY(dialog);
        mapCountsFile(*dialog);
        okButton(*dialog)->click();
        waitForSource(window, good);
        const auto shown = window.source()->recording;

        window.editColumnMapping();
        dialog = openDialog(window);
        QVERIFY(dialog);
        QCOMPARE(dialog->mapping(), *window.source()->origin.mapping); // the current mapping
        setRole(*dialog, 5, ColumnRole::Gyro);                         // the text column
        QVERIFY2(dialog->problem().startsWith(good + QStringLiteral(":3:6: expected a number")),
                 qPrintable(dialog->problem()));
        QVERIFY(dialog->problem().contains(QStringLiteral("ok")));
        // The offending field is the current one of the preview (line 3 is its first row).
        const QModelIndex current =
            dialog->findChild<QTableView*>()->selectionModel()->currentIndex();
        QCOMPARE(current.row(), 1);
        QCOMPARE(current.column(), 5);
        QVERIFY(!okButton(*dialog)->isEnabled());
        // The other choices stay; undoing the mistake makes the mapping good again.
        QCOMPARE(dialog->mapping().roles[4], ColumnRole::Reference);
        setRole(*dialog, 5, ColumnRole::Ignore);
        QVERIFY(dialog->problem().isEmpty());
        dialog->reject();
        QVERIFY(window.source()->recording == shown);

        // A bad line past the preview: the load fails with its place, the data stay.
        QSignalSpy failures(&window, &MainWindow::loadFailed);
        window.openFileAskingMapping(bad); // same layout: the remembered mapping
        QTRY_COMPARE_WITH_TIMEOUT(failures.count(), 1, kTimeoutMs);
        const QString message = failures.front().at(0).toString();
        QVERIFY2(message.startsWith(bad + QStringLiteral(":45:3:")), qPrintable(message));
        QVERIFY(window.source()->recording == shown);
    }

    // A row with one field too many: the roles cover the file's columns only, so the first
    // message is the reader's own (line 3, field 4), not a role on a column the file lacks.
    void aLongRowGivesTheReadersFirstError() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("long.csv"));
        QFile file(path);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write("time_s,gyro1_dps,gyro2_dps\n0,0.1,0.2\n0.01,0.1,0.2,0.3\n0.02,0.1,0.2\n");
        file.close();
        ColumnMappingDialog dialog(path, detectedMapping(path));
        QCOMPARE(dialog.columnCount(), 3);
        QCOMPARE(dialog.previewModel()->columnCount(), 4); // the extra field stays visible
        QVERIFY2(
            dialog.problem().startsWith(path + QStringLiteral(":3:4: expected 3 fields, found 4")),
            qPrintable(dialog.problem()));
        const QModelIndex current =
            dialog.findChild<QTableView*>()->selectionModel()->currentIndex();
        QCOMPARE(current.row(), 2);    // the preview's second data row is line 3
        QCOMPARE(current.column(), 3); // its fourth field
        QVERIFY(!okButton(dialog)->isEnabled());
    }

    // A recording with a board reset: the file's first error names the marker line; with a
    // segment chosen the preview (segment 1's rows) reads and the mapping carries it.
    void aSegmentIsChosenForARecordingWithBoardResets() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("reset.csv"));
        QFile file(path);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write("time_s,gyro1_dps,gyro2_dps\n0,0.1,0.2\n0.01,0.1,0.2\n"
                   "# segment 2: board reset after time_s=0.01 s, the samples below start "
                   "again\n0,0.3,0.4\n0.01,0.3,0.4\n");
        file.close();
        ColumnMappingDialog dialog(path, detectedMapping(path));
        QVERIFY2(dialog.problem().startsWith(path + QStringLiteral(":4: a board reset starts "
                                                                   "segment 2 here")),
                 qPrintable(dialog.problem()));
        QVERIFY(!okButton(dialog)->isEnabled());
        auto* segment = dialog.findChild<QSpinBox*>(QStringLiteral("segment"));
        QVERIFY(segment);
        segment->setValue(2);
        QVERIFY2(dialog.problem().isEmpty(), qPrintable(dialog.problem()));
        QVERIFY(okButton(dialog)->isEnabled());
        QCOMPARE(dialog.mapping().segment, std::optional<int>(2));
        // The whole file through the mapping: segment 2's samples.
        const CsvReadResult read =
            readCsvFile(path.toStdString(), csvReadOptions(dialog.mapping()));
        QCOMPARE(read.recording.sampleCount(), Eigen::Index{2});
        QCOMPARE(read.recording.ratesDps(0, 0), 0.3);
        segment->setValue(0);
        QCOMPARE(dialog.mapping().segment, std::nullopt);
    }

    void aSessionKeepsTheMapping() {
        QTemporaryDir dir;
        const QString data = writeCountsFile(dir.filePath(QStringLiteral("a.csv")), 80, 0);
        const QString sessionPath = dir.filePath(QStringLiteral("s.vgyro.json"));
        {
            MainWindow window;
            window.show();
            window.openFileAskingMapping(data);
            ColumnMappingDialog* dialog = openDialog(window);
            QVERIFY(dialog);
            mapCountsFile(*dialog);
            okButton(*dialog)->click();
            waitForSource(window, data);
            QTRY_VERIFY_WITH_TIMEOUT(window.lastResult() && !window.isBusy(), kTimeoutMs);
            window.saveSession(sessionPath);
        }
        QSettings().clear(); // the session alone must bring the mapping back
        MainWindow reopened;
        reopened.show();
        reopened.openSession(sessionPath);
        waitForSource(reopened, data);
        verifyCountsRecording(*reopened.source()->recording, 80, 0);
    }

    void mappingsRoundTripThroughSessionJson() {
        Session session;
        session.origin = SourceOrigin{};
        session.origin->filePath = QStringLiteral("/data/a.csv");
        ColumnMapping csv;
        csv.delimiter = Delimiter::Tab;
        csv.hasHeader = false;
        csv.commentPrefix = "%";
        csv.roles = {ColumnRole::Time, ColumnRole::Gyro, ColumnRole::Ignore, ColumnRole::Gyro,
                     ColumnRole::Reference};
        csv.skipBadLines = true;
        csv.segment = 3;
        csv.scale = {0.5, 0.25};
        csv.offset = {1.0};
        session.origin->mapping = csv;
        const Session back = sessionFromJson(sessionToJson(session, QStringLiteral("/data")),
                                             QStringLiteral("s.json"), QStringLiteral("/data"));
        QCOMPARE(back.origin->mapping, session.origin->mapping);

        ColumnMapping mat;
        mat.format = ColumnMapping::Format::Mat;
        mat.matVariable = "logsout.gyro";
        mat.orientation = MatOrientation::SamplesInColumns;
        mat.fsHz = 200.0;
        QCOMPARE(columnMappingFromJson(columnMappingToJson(mat), QStringLiteral("x")), mat);
    }

    void aBrokenMappingFieldIsNamed() {
        const QByteArray json =
            R"({"format": "vgyro-session", "version": 1,
                "source": {"kind": "file", "path": "/data/a.csv",
                           "mapping": {"format": "csv", "delimiter": "comma", "header": true,
                                       "comment": "#", "roles": ["time", "gyro", "speed"],
                                       "skip_bad_lines": false, "scale": [], "offset": []}}})";
        try {
            sessionFromJson(json, QStringLiteral("s.json"), QStringLiteral("/data"));
            QFAIL("no JsonFieldError");
        } catch (const JsonFieldError& error) {
            const QString what = QString::fromUtf8(error.what());
            QVERIFY2(what.startsWith(QStringLiteral("s.json: field 'source.mapping.roles'")),
                     qPrintable(what));
            QVERIFY(what.contains(QStringLiteral("\"speed\"")));
        }
    }

    void matVariablesAreListedAndChecked() {
        QTemporaryDir dir;
        Recording recording;
        recording.fsHz = 100.0;
        recording.ratesDps = Eigen::MatrixXd::Random(3, 50);
        recording.channelNames = {"x", "y", "z"};
        recording.timeS = Eigen::VectorXd::LinSpaced(50, 0.0, 0.49);
        const QString shortFile = dir.filePath(QStringLiteral("a.mat"));
        const QString longFile = dir.filePath(QStringLiteral("b.mat"));
        writeMatFile(shortFile.toStdString(), recording);
        recording.ratesDps = Eigen::MatrixXd::Random(3, 80);
        recording.timeS = Eigen::VectorXd::LinSpaced(80, 0.0, 0.79);
        writeMatFile(longFile.toStdString(), recording);
        // The same variables, another length: the same layout.
        QCOMPARE(fileLayoutKey(shortFile), fileLayoutKey(longFile));

        ColumnMappingDialog dialog(longFile, detectedMapping(longFile));
        auto* variables = dialog.findChild<QTableWidget*>(QStringLiteral("variables"));
        QVERIFY(variables);
        int matrixRow = -1;
        int namesRow = -1;
        for (int row = 1; row < variables->rowCount(); ++row) {
            const QString name = variables->item(row, 0)->text();
            matrixRow = name == QStringLiteral("vgyro") ? row : matrixRow;
            namesRow = name == QStringLiteral("vgyro_columns") ? row : namesRow;
        }
        QVERIFY(matrixRow > 0 && namesRow > 0);
        QCOMPARE(variables->item(matrixRow, 2)->text(), QStringLiteral("80 x 4"));
        variables->selectRow(namesRow);
        QVERIFY2(dialog.problem().contains(QStringLiteral("char")), qPrintable(dialog.problem()));
        QVERIFY(!okButton(dialog)->isEnabled());
        variables->selectRow(matrixRow);
        dialog.findChild<QComboBox*>(QStringLiteral("orientation"))->setCurrentIndex(1);
        QVERIFY(dialog.problem().isEmpty());
        const ColumnMapping mapping = dialog.mapping();
        QCOMPARE(mapping.matVariable, std::optional<std::string>("vgyro"));
        QCOMPARE(mapping.orientation, MatOrientation::SamplesInRows);
        const LoadOutcome loaded = loadRecordingFile(longFile, nullptr, mapping);
        QVERIFY2(loaded.source, qPrintable(loaded.error));
        QVERIFY(loaded.source->recording->ratesDps.isApprox(recording.ratesDps));
    }

    void onlyTheHeadOfTheFileIsRead() {
        QTemporaryDir dir;
        const QString path = writeCountsFile(dir.filePath(QStringLiteral("long.csv")), 5000, 0);
        const FileHead head = readFileHead(path);
        QVERIFY(!head.wholeFile);
        QCOMPARE(std::count(head.text.begin(), head.text.end(), '\n'),
                 static_cast<std::ptrdiff_t>(kHeadMaxLines));
        // A byte limit inside a line keeps the whole lines before it only.
        const FileHead cut = readFileHead(path, kHeadMaxLines, 100);
        QVERIFY(!cut.wholeFile);
        QVERIFY(cut.text.ends_with('\n') && cut.text.size() <= 100);
        QCOMPARE(QByteArray::fromStdString(cut.text),
                 QByteArray("# logger v2, raw ADC counts\n") + kHeader + '\n' + "0;1;2;3;0;ok\n");
        const QString shortFile = writeCountsFile(dir.filePath(QStringLiteral("s.csv")), 3, 0);
        const FileHead whole = readFileHead(shortFile);
        QVERIFY(whole.wholeFile);
        QCOMPARE(std::count(whole.text.begin(), whole.text.end(), '\n'), 5);
    }

    // Pictures of the dialog for review: a good text mapping, a bad one, a .mat file.
    void theDialogRendersForReview() {
        QTemporaryDir dir;
        const QString path = writeCountsFile(dir.filePath(QStringLiteral("logger.csv")), 40, 0);
        ColumnMappingDialog dialog(path, detectedMapping(path));
        mapCountsFile(dialog);
        save(dialog, QStringLiteral("column-mapping-dialog.png"));
        setRole(dialog, 5, ColumnRole::Gyro);
        save(dialog, QStringLiteral("column-mapping-dialog-error.png"));

        Recording recording;
        recording.fsHz = 100.0;
        recording.ratesDps = Eigen::MatrixXd::Zero(4, 30);
        recording.channelNames = {"a", "b", "c", "d"};
        recording.timeS = Eigen::VectorXd::LinSpaced(30, 0.0, 0.29);
        const QString mat = dir.filePath(QStringLiteral("array.mat"));
        writeMatFile(mat.toStdString(), recording);
        ColumnMappingDialog matDialog(mat, detectedMapping(mat));
        save(matDialog, QStringLiteral("column-mapping-dialog-mat.png"));
    }

private:
    static void save(ColumnMappingDialog& dialog, const QString& name) {
        dialog.resize(900, 640);
        dialog.show();
        QVERIFY(QTest::qWaitForWindowExposed(&dialog));
        const QImage image = dialog.grab().toImage();
        QVERIFY(image.width() >= 900);
        QVERIFY(image.save(QStringLiteral(VGYRO_COLUMN_MAPPING_PNG_DIR "/") + name));
    }
};

QTEST_MAIN(ColumnMappingTest)
#include "column_mapping_test.moc"
