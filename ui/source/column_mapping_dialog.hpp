#pragma once
// Asks how to read a recording: for text, a preview of its first rows with a role per
// column (time [s], reference [deg/s], gyro [deg/s], ignore), the delimiter, header and
// comment prefix; for .mat, the variable and its orientation; for both the sample rate
// and the calibration. The choice is checked live by the core reader on the preview
// lines, and OK stays disabled while it fails. Only the head of the file is read.

#include "core/io/mat_file.hpp"
#include "ui/source/column_mapping.hpp"

#include <QDialog>
#include <string>
#include <vector>

class QAbstractItemModel;
class QCheckBox;
class QComboBox;
class QDialogButtonBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QSpinBox;
class QStandardItemModel;
class QTableView;
class QTableWidget;

namespace vgyro::ui {

class ColumnMappingDialog : public QDialog {
    Q_OBJECT
public:
    // How many data rows the preview shows and the check parses.
    static constexpr int kPreviewRows = 20;

    // Reads the head of the file (text) or its variable list (.mat). Throws
    // std::runtime_error, CsvError or MatError when the file cannot be read.
    ColumnMappingDialog(const QString& path, const ColumnMapping& initial,
                        QWidget* parent = nullptr);

    // What the fields say now; fsHz, scale and offset hold what parses.
    ColumnMapping mapping() const;
    // The reader's first complaint about the preview lines (file:line:column: ...), or the
    // fields' own; empty when the preview reads.
    QString problem() const { return problem_; }

    // Text files: row 0 holds the role boxes, row 1 + r the preview's data row r.
    QAbstractItemModel* previewModel() const;
    QComboBox* roleBox(int column) const;
    int columnCount() const { return static_cast<int>(roleBoxes_.size()); }

private:
    QWidget* createTextSection(const ColumnMapping& initial);
    QWidget* createMatSection(const ColumnMapping& initial);
    QWidget* createRateSection(const ColumnMapping& initial);
    // Options that change how lines split: a new preview (and roles, if the column count
    // changes).
    void rebuildPreview();
    void setRoleBoxes(const std::vector<ColumnRole>& roles);
    // Ignored columns' values in grey.
    void shadeIgnoredColumns();
    void check();
    QString checkText();
    QString checkMat();
    void showProblem(const QString& text);
    // Selects and scrolls to the preview field of a reader error (1-based), if shown.
    void showField(std::size_t line, std::size_t column);

    QString path_;
    ColumnMapping::Format format_;
    std::string head_;                      // the file's first lines (text files)
    std::string previewText_;               // head_ up to the last preview row: what check() parses
    std::vector<std::size_t> previewLines_; // the file line of each preview row
    std::vector<MatVariableInfo> variables_;

    QComboBox* delimiter_ = nullptr;
    QCheckBox* header_ = nullptr;
    QLineEdit* comment_ = nullptr;
    QCheckBox* skipBadLines_ = nullptr;
    QSpinBox* segment_ = nullptr; // 0: a file without board resets
    QTableView* previewView_ = nullptr;
    QStandardItemModel* preview_ = nullptr;
    std::vector<QComboBox*> roleBoxes_;
    QTableWidget* variableTable_ = nullptr;
    QComboBox* orientation_ = nullptr;
    QDoubleSpinBox* fsHz_ = nullptr;
    QLineEdit* scale_ = nullptr;
    QLineEdit* offset_ = nullptr;
    QLabel* status_ = nullptr;
    QDialogButtonBox* buttons_ = nullptr;
    QString problem_;
};

} // namespace vgyro::ui
