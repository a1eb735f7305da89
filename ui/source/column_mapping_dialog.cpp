#include "ui/source/column_mapping_dialog.hpp"

#include "core/io/csv_scan.hpp"
#include "ui/source/file_layout.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPushButton>
#include <QRegularExpression>
#include <QSpinBox>
#include <QStandardItemModel>
#include <QTableView>
#include <QTableWidget>
#include <QVBoxLayout>
#include <array>
#include <cmath>
#include <limits>
#include <string_view>

namespace vgyro::ui {

namespace {

constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";
constexpr std::array kRoleChoices = {ColumnRole::Time, ColumnRole::Reference, ColumnRole::Gyro,
                                     ColumnRole::Ignore};
constexpr std::array kDelimiters = {Delimiter::Comma, Delimiter::Semicolon, Delimiter::Tab,
                                    Delimiter::Whitespace};
constexpr std::array kOrientations = {MatOrientation::Auto, MatOrientation::SamplesInRows,
                                      MatOrientation::SamplesInColumns};

QString delimiterLabel(Delimiter delimiter) {
    switch (delimiter) {
    case Delimiter::Comma:
        return QStringLiteral("comma  ,");
    case Delimiter::Semicolon:
        return QStringLiteral("semicolon  ;");
    case Delimiter::Tab:
        return QStringLiteral("tab");
    case Delimiter::Whitespace:
        break;
    }
    return QStringLiteral("spaces and tabs");
}

QString numbersText(const std::vector<double>& values) {
    QStringList items;
    for (const double v : values) {
        items << QString::number(v, 'g', 12);
    }
    return items.join(QStringLiteral(", "));
}

// "0.01, 0.02" as numbers; the first item that is not a finite number, if any.
std::vector<double> parseNumbers(const QString& text, QString& badItem) {
    std::vector<double> values;
    for (const QString& item :
         text.split(QRegularExpression(QStringLiteral("[,;\\s]+")), Qt::SkipEmptyParts)) {
        bool ok = false;
        const double v = QLocale::c().toDouble(item, &ok);
        if (!ok || !std::isfinite(v)) {
            badItem = item;
            return {};
        }
        values.push_back(v);
    }
    return values;
}

QString sizeText(const std::vector<std::size_t>& dimensions) {
    QStringList sides;
    for (const std::size_t d : dimensions) {
        sides << QString::number(d);
    }
    return sides.join(QStringLiteral(" x "));
}

} // namespace

ColumnMappingDialog::ColumnMappingDialog(const QString& path, const ColumnMapping& initial,
                                         QWidget* parent)
    : QDialog(parent)
    , path_(path)
    , format_(isMatFile(path) ? ColumnMapping::Format::Mat : ColumnMapping::Format::Csv)
    , status_(new QLabel)
    , buttons_(new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel)) {
    setWindowTitle(QStringLiteral("Column mapping: %1").arg(QFileInfo(path).fileName()));
    auto* layout = new QVBoxLayout(this);
    auto* fileLabel = new QLabel(path);
    fileLabel->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(fileLabel);
    if (format_ == ColumnMapping::Format::Csv) {
        head_ = readFileHead(path).text;
        layout->addWidget(createTextSection(initial), 1);
    } else {
        variables_ = listMatVariables(path.toStdString());
        layout->addWidget(createMatSection(initial), 1);
    }
    layout->addWidget(createRateSection(initial));
    status_->setWordWrap(true);
    status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(status_);
    buttons_->button(QDialogButtonBox::Ok)->setText(QStringLiteral("Load"));
    layout->addWidget(buttons_);
    connect(buttons_, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons_, &QDialogButtonBox::rejected, this, &QDialog::reject);

    if (format_ == ColumnMapping::Format::Csv) {
        rebuildPreview();
        // A remembered or session mapping keeps its roles when the file still fits it.
        if (initial.format == ColumnMapping::Format::Csv &&
            static_cast<int>(initial.roles.size()) == columnCount()) {
            setRoleBoxes(initial.roles);
        }
    }
    check();
    resize(900, 640);
}

QWidget* ColumnMappingDialog::createTextSection(const ColumnMapping& initial) {
    delimiter_ = new QComboBox;
    delimiter_->setObjectName(QStringLiteral("delimiter"));
    for (const Delimiter d : kDelimiters) {
        delimiter_->addItem(delimiterLabel(d), static_cast<int>(d));
    }
    delimiter_->setCurrentIndex(delimiter_->findData(static_cast<int>(initial.delimiter)));
    header_ = new QCheckBox(QStringLiteral("the first line holds the column names"));
    header_->setObjectName(QStringLiteral("header"));
    header_->setChecked(initial.hasHeader);
    comment_ = new QLineEdit(QString::fromStdString(initial.commentPrefix));
    comment_->setObjectName(QStringLiteral("comment"));
    comment_->setMaximumWidth(80);
    comment_->setToolTip(QStringLiteral("lines starting with this are skipped; empty: none"));
    skipBadLines_ =
        new QCheckBox(QStringLiteral("skip bad lines (non-numbers, wrong field count)"));
    skipBadLines_->setObjectName(QStringLiteral("skipBadLines"));
    skipBadLines_->setChecked(initial.skipBadLines);
    segment_ = new QSpinBox;
    segment_->setObjectName(QStringLiteral("segment"));
    segment_->setRange(0, std::numeric_limits<int>::max());
    segment_->setSpecialValueText(QStringLiteral("no board resets"));
    segment_->setValue(initial.segment.value_or(0));
    segment_->setToolTip(QStringLiteral("a recording with board resets ('# segment N:' lines, "
                                        "where the time starts again) is read one segment at "
                                        "a time"));

    preview_ = new QStandardItemModel(this);
    previewView_ = new QTableView;
    previewView_->setModel(preview_);
    previewView_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    previewView_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);

    auto* group = new QGroupBox(
        QStringLiteral("Text format and columns (first %1 data rows)").arg(kPreviewRows));
    auto* form = new QFormLayout;
    form->addRow(QStringLiteral("delimiter"), delimiter_);
    form->addRow(QStringLiteral("header"), header_);
    form->addRow(QStringLiteral("comment prefix"), comment_);
    form->addRow(QString(), skipBadLines_);
    form->addRow(QStringLiteral("segment"), segment_);
    auto* groupLayout = new QVBoxLayout(group);
    groupLayout->addLayout(form);
    groupLayout->addWidget(previewView_, 1);

    const auto rebuild = [this] {
        rebuildPreview();
        check();
    };
    connect(delimiter_, &QComboBox::currentIndexChanged, this, rebuild);
    connect(header_, &QCheckBox::toggled, this, rebuild);
    connect(comment_, &QLineEdit::textChanged, this, rebuild);
    connect(skipBadLines_, &QCheckBox::toggled, this, &ColumnMappingDialog::check);
    connect(segment_, &QSpinBox::valueChanged, this, &ColumnMappingDialog::check);
    return group;
}

QWidget* ColumnMappingDialog::createMatSection(const ColumnMapping& initial) {
    variableTable_ = new QTableWidget(static_cast<int>(variables_.size()) + 1, 3);
    variableTable_->setObjectName(QStringLiteral("variables"));
    variableTable_->setHorizontalHeaderLabels(
        {QStringLiteral("variable"), QStringLiteral("class"), QStringLiteral("size")});
    variableTable_->verticalHeader()->hide();
    variableTable_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    variableTable_->setSelectionBehavior(QAbstractItemView::SelectRows);
    variableTable_->setSelectionMode(QAbstractItemView::SingleSelection);
    variableTable_->horizontalHeader()->setStretchLastSection(true);
    variableTable_->setItem(0, 0, new QTableWidgetItem(QStringLiteral("(detect)")));
    variableTable_->setItem(
        0, 1,
        new QTableWidgetItem(QStringLiteral("the only numeric matrix or time/values struct")));
    int selected = 0;
    for (std::size_t i = 0; i < variables_.size(); ++i) {
        const MatVariableInfo& v = variables_[i];
        const int row = static_cast<int>(i) + 1;
        variableTable_->setItem(row, 0, new QTableWidgetItem(QString::fromStdString(v.name)));
        variableTable_->setItem(row, 1, new QTableWidgetItem(QString::fromStdString(v.className)));
        variableTable_->setItem(row, 2, new QTableWidgetItem(sizeText(v.dimensions)));
        if (initial.matVariable == v.name) {
            selected = row;
        }
    }
    variableTable_->selectRow(selected);
    variableTable_->resizeColumnsToContents();

    orientation_ = new QComboBox;
    orientation_->setObjectName(QStringLiteral("orientation"));
    orientation_->addItem(QStringLiteral("automatic: samples along the longer side"));
    orientation_->addItem(QStringLiteral("one sample per row (K x C)"));
    orientation_->addItem(QStringLiteral("one sample per column (C x K, Simulink \"To File\")"));
    for (std::size_t i = 0; i < kOrientations.size(); ++i) {
        if (kOrientations[i] == initial.orientation) {
            orientation_->setCurrentIndex(static_cast<int>(i));
        }
    }
    auto* group = new QGroupBox(QStringLiteral("MATLAB variable"));
    auto* layout = new QVBoxLayout(group);
    layout->addWidget(variableTable_, 1);
    auto* form = new QFormLayout;
    form->addRow(QStringLiteral("orientation"), orientation_);
    layout->addLayout(form);
    layout->addWidget(new QLabel(
        QStringLiteral("Columns: time is column 1 when it increases (or named by "
                       "<variable>_columns), then the gyros [deg/s] and a reference [deg/s].")));
    connect(variableTable_, &QTableWidget::itemSelectionChanged, this, &ColumnMappingDialog::check);
    connect(orientation_, &QComboBox::currentIndexChanged, this, &ColumnMappingDialog::check);
    return group;
}

QWidget* ColumnMappingDialog::createRateSection(const ColumnMapping& initial) {
    fsHz_ = new QDoubleSpinBox;
    fsHz_->setObjectName(QStringLiteral("fsHz"));
    fsHz_->setRange(0.0, 1e7);
    fsHz_->setDecimals(3);
    fsHz_->setSuffix(QStringLiteral(" Hz"));
    fsHz_->setSpecialValueText(QStringLiteral("from the time column or the file"));
    fsHz_->setValue(initial.fsHz.value_or(0.0));
    fsHz_->setToolTip(QStringLiteral("needed when there is no time column; with one, the time "
                                     "stamps must agree with it within 1 %"));
    scale_ = new QLineEdit(numbersText(initial.scale));
    scale_->setObjectName(QStringLiteral("scale"));
    scale_->setPlaceholderText(QStringLiteral("1 (raw values are deg/s)"));
    scale_->setToolTip(QStringLiteral("one value for every gyro, or one per gyro"));
    offset_ = new QLineEdit(numbersText(initial.offset));
    offset_->setObjectName(QStringLiteral("offset"));
    offset_->setPlaceholderText(QStringLiteral("0"));
    offset_->setToolTip(scale_->toolTip());

    auto* group = new QGroupBox(
        QString::fromUtf8("Sample rate and calibration: rate [deg/s] = raw \u00d7 scale + offset"));
    auto* form = new QFormLayout(group);
    form->addRow(QStringLiteral("sample rate fs [Hz]"), fsHz_);
    form->addRow(QStringLiteral("scale [deg/s per raw unit]"), scale_);
    form->addRow(QStringLiteral("offset [deg/s]"), offset_);
    connect(fsHz_, &QDoubleSpinBox::valueChanged, this, &ColumnMappingDialog::check);
    connect(scale_, &QLineEdit::textChanged, this, &ColumnMappingDialog::check);
    connect(offset_, &QLineEdit::textChanged, this, &ColumnMappingDialog::check);
    return group;
}

ColumnMapping ColumnMappingDialog::mapping() const {
    ColumnMapping mapping;
    mapping.format = format_;
    if (format_ == ColumnMapping::Format::Csv) {
        mapping.delimiter = static_cast<Delimiter>(delimiter_->currentData().toInt());
        mapping.hasHeader = header_->isChecked();
        mapping.commentPrefix = comment_->text().trimmed().toStdString();
        mapping.skipBadLines = skipBadLines_->isChecked();
        if (segment_->value() > 0) {
            mapping.segment = segment_->value();
        }
        for (const QComboBox* box : roleBoxes_) {
            mapping.roles.push_back(kRoleChoices[static_cast<std::size_t>(box->currentIndex())]);
        }
    } else {
        const QList<QTableWidgetItem*> selected = variableTable_->selectedItems();
        const int row = selected.isEmpty() ? 0 : selected.front()->row();
        if (row > 0) {
            mapping.matVariable = variables_[static_cast<std::size_t>(row - 1)].name;
        }
        mapping.orientation = kOrientations[static_cast<std::size_t>(orientation_->currentIndex())];
    }
    if (fsHz_->value() > 0.0) {
        mapping.fsHz = fsHz_->value();
    }
    QString bad;
    mapping.scale = parseNumbers(scale_->text(), bad);
    mapping.offset = parseNumbers(offset_->text(), bad);
    return mapping;
}

QAbstractItemModel* ColumnMappingDialog::previewModel() const {
    return preview_;
}

QComboBox* ColumnMappingDialog::roleBox(int column) const {
    return roleBoxes_.at(static_cast<std::size_t>(column));
}

void ColumnMappingDialog::rebuildPreview() {
    const ColumnMapping current = mapping();
    const auto delimiter = current.delimiter;
    std::vector<std::vector<std::string>> rows;
    std::vector<std::string> names;
    // A UTF-8 byte order mark is no part of the first column's name (the reader skips it).
    const std::size_t textBegin =
        std::string_view(head_).starts_with(kUtf8Bom) ? kUtf8Bom.size() : 0;
    scan::LineCursor lines(head_, textBegin, 1);
    scan::TextLine line;
    previewText_.clear();
    previewLines_.clear();
    while (static_cast<int>(rows.size()) < kPreviewRows && lines.next(line)) {
        previewText_ = head_.substr(0, line.endOffset);
        if (scan::classify(line.text, current.commentPrefix) != scan::LineKind::Content) {
            continue;
        }
        std::vector<std::string> fields = scan::splitFields(line.text, delimiter);
        if (current.hasHeader && names.empty() && rows.empty()) {
            names = std::move(fields);
            continue;
        }
        rows.push_back(std::move(fields));
        previewLines_.push_back(line.number);
    }
    // The reader takes the field count of the header (or of the first data row): only those
    // columns get a role; a longer row shows its extra fields for the reader's error to point at.
    const std::size_t fieldCount =
        !names.empty() ? names.size() : (rows.empty() ? 0 : rows.front().size());
    std::size_t columns = fieldCount;
    for (const auto& row : rows) {
        columns = std::max(columns, row.size());
    }

    preview_->clear();
    preview_->setColumnCount(static_cast<int>(columns));
    preview_->setRowCount(static_cast<int>(rows.size()) + 1);
    for (std::size_t c = 0; c < columns; ++c) {
        const QString name = c < names.size() ? QString::fromStdString(names[c]) : QString();
        preview_->setHorizontalHeaderItem(
            static_cast<int>(c),
            new QStandardItem(name.isEmpty() ? QStringLiteral("column %1").arg(c + 1)
                                             : QStringLiteral("%1: %2").arg(c + 1).arg(name)));
    }
    preview_->setVerticalHeaderItem(0, new QStandardItem(QStringLiteral("role")));
    for (std::size_t r = 0; r < rows.size(); ++r) {
        const int row = static_cast<int>(r) + 1;
        preview_->setVerticalHeaderItem(
            row, new QStandardItem(QStringLiteral("line %1").arg(previewLines_[r])));
        for (std::size_t c = 0; c < rows[r].size(); ++c) {
            auto* item = new QStandardItem(QString::fromStdString(rows[r][c]));
            item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            preview_->setItem(row, static_cast<int>(c), item);
        }
    }

    // The same columns keep their roles; another column count starts from detection.
    std::vector<ColumnRole> roles = current.roles;
    if (roles.size() != fieldCount) {
        const CsvLayout layout{delimiter, current.hasHeader, names, fieldCount, 0};
        roles = detectedRoles(layout);
    }
    setRoleBoxes(roles);
}

void ColumnMappingDialog::setRoleBoxes(const std::vector<ColumnRole>& roles) {
    roleBoxes_.clear();
    for (std::size_t c = 0; c < roles.size(); ++c) {
        auto* box = new QComboBox;
        for (const ColumnRole role : kRoleChoices) {
            box->addItem(QString::fromLatin1(columnRoleLabel(role)));
        }
        box->setCurrentIndex(static_cast<int>(
            std::find(kRoleChoices.begin(), kRoleChoices.end(), roles[c]) - kRoleChoices.begin()));
        connect(box, &QComboBox::currentIndexChanged, this, &ColumnMappingDialog::check);
        previewView_->setIndexWidget(preview_->index(0, static_cast<int>(c)), box);
        roleBoxes_.push_back(box);
    }
    previewView_->resizeColumnsToContents();
}

void ColumnMappingDialog::shadeIgnoredColumns() {
    const QBrush ignored = palette().brush(QPalette::Disabled, QPalette::Text);
    for (std::size_t c = 0; c < roleBoxes_.size(); ++c) {
        const bool used = kRoleChoices[static_cast<std::size_t>(roleBoxes_[c]->currentIndex())] !=
                          ColumnRole::Ignore;
        for (int row = 1; row < preview_->rowCount(); ++row) {
            if (QStandardItem* item = preview_->item(row, static_cast<int>(c))) {
                item->setForeground(used ? QBrush() : ignored);
            }
        }
    }
}

void ColumnMappingDialog::check() {
    if (format_ == ColumnMapping::Format::Csv) {
        shadeIgnoredColumns();
    }
    QString bad;
    parseNumbers(scale_->text(), bad);
    if (!bad.isEmpty()) {
        showProblem(QStringLiteral("scale: '%1' is not a number").arg(bad));
        return;
    }
    parseNumbers(offset_->text(), bad);
    if (!bad.isEmpty()) {
        showProblem(QStringLiteral("offset: '%1' is not a number").arg(bad));
        return;
    }
    try {
        const QString summary = format_ == ColumnMapping::Format::Csv ? checkText() : checkMat();
        problem_.clear();
        status_->setStyleSheet({});
        status_->setText(summary);
        buttons_->button(QDialogButtonBox::Ok)->setEnabled(true);
    } catch (const CsvError& error) {
        showProblem(QString::fromUtf8(error.what()));
        showField(error.line(), error.column());
    } catch (const std::exception& error) {
        showProblem(QString::fromUtf8(error.what()));
    }
}

void ColumnMappingDialog::showField(std::size_t line, std::size_t column) {
    const auto row = std::find(previewLines_.begin(), previewLines_.end(), line);
    if (row == previewLines_.end() || column == 0) {
        return;
    }
    const QModelIndex field = preview_->index(static_cast<int>(row - previewLines_.begin()) + 1,
                                              static_cast<int>(column) - 1);
    previewView_->setCurrentIndex(field);
    previewView_->scrollTo(field);
}

QString ColumnMappingDialog::checkText() {
    CsvReadOptions options = csvReadOptions(mapping());
    if (options.segment) {
        // The preview holds the file's first rows, of segment 1: a later segment's rows are
        // read with the whole file.
        options.segment = 1;
    }
    const CsvReadResult result = parseCsv(previewText_, path_.toStdString(), options);
    const CsvReport& report = result.report;
    QString summary = QStringLiteral("The first %1 data rows read: %2 gyros")
                          .arg(report.dataLines)
                          .arg(result.recording.gyroCount());
    summary += report.timeColumn ? QStringLiteral(", time [s] in column %1").arg(*report.timeColumn)
                                 : QStringLiteral(", no time column");
    summary += report.referenceColumn
                   ? QStringLiteral(", reference [deg/s] in column %1").arg(*report.referenceColumn)
                   : QStringLiteral(", no reference");
    summary += QStringLiteral(", fs %1 Hz%2.")
                   .arg(report.fsHz, 0, 'g', 6)
                   .arg(report.fsEstimated ? QStringLiteral(" (from the time stamps)") : QString());
    if (report.skippedLines > 0) {
        summary += QStringLiteral(" %1 bad lines skipped.").arg(report.skippedLines);
    }
    return summary;
}

QString ColumnMappingDialog::checkMat() {
    const ColumnMapping current = mapping();
    if (!current.matVariable) {
        return QStringLiteral("The reader picks the variable.");
    }
    for (const MatVariableInfo& v : variables_) {
        if (v.name != *current.matVariable) {
            continue;
        }
        if (!v.isRealNumeric && v.className != "struct") {
            throw MatError(path_.toStdString(), v.name,
                           v.className + " is not a real numeric matrix or a time/values struct");
        }
        if (v.isRealNumeric &&
            (v.dimensions.size() != 2 || v.dimensions[0] < 2 || v.dimensions[1] < 2)) {
            throw MatError(path_.toStdString(), v.name,
                           "size " + sizeText(v.dimensions).toStdString() +
                               ": expected a 2-D matrix with at least 2 rows and 2 columns");
        }
    }
    return QStringLiteral("Variable '%1' is read.")
        .arg(QString::fromStdString(*current.matVariable));
}

void ColumnMappingDialog::showProblem(const QString& text) {
    problem_ = text;
    status_->setStyleSheet(QStringLiteral("color: #b00020;"));
    status_->setText(text);
    buttons_->button(QDialogButtonBox::Ok)->setEnabled(false);
}

} // namespace vgyro::ui
