#include "ui/views/table_model.hpp"

#include "core/io/text_format.hpp"

#include <algorithm>
#include <cmath>
#include <variant>

namespace vgyro::ui {

TableModel::TableModel(QObject* parent)
    : QAbstractTableModel(parent) {}

namespace {

// Every number of the column is a whole number (NaN cells and text do not count).
bool holdsWholeNumbers(const Table& table, std::size_t column) {
    bool any = false;
    for (const std::vector<Table::Cell>& row : table.rows()) {
        if (const double* number = std::get_if<double>(&row[column]);
            number && !std::isnan(*number)) {
            if (!std::isfinite(*number) || std::trunc(*number) != *number) {
                return false;
            }
            any = true;
        }
    }
    return any;
}

} // namespace

void TableModel::setTable(Table table) {
    wholeNumbers_.assign(table.columns().size(), false);
    for (std::size_t c = 0; c < table.columns().size(); ++c) {
        wholeNumbers_[c] = holdsWholeNumbers(table, c);
    }
    const bool sameShape = table_ && table_->columns().size() == table.columns().size() &&
                           table_->rows().size() == table.rows().size();
    if (sameShape) {
        // Same rows and columns (a new q_omega): keep the view's selection and scrolling.
        table_ = std::move(table);
        emit dataChanged(index(0, 0), index(rowCount() - 1, columnCount() - 1));
        emit headerDataChanged(Qt::Horizontal, 0, columnCount() - 1);
        return;
    }
    beginResetModel();
    table_ = std::move(table);
    endResetModel();
}

void TableModel::clear() {
    beginResetModel();
    table_.reset();
    wholeNumbers_.clear();
    endResetModel();
}

int TableModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() || !table_ ? 0 : static_cast<int>(table_->rows().size());
}

int TableModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() || !table_ ? 0 : static_cast<int>(table_->columns().size());
}

QVariant TableModel::data(const QModelIndex& index, int role) const {
    if (!table_ || !index.isValid()) {
        return {};
    }
    const auto row = static_cast<std::size_t>(index.row());
    const auto column = static_cast<std::size_t>(index.column());
    if (role == Qt::DisplayRole) {
        return cellText(row, column);
    }
    if (role == Qt::TextAlignmentRole) {
        return QVariant::fromValue(table_->isNumericColumn(column)
                                       ? Qt::AlignRight | Qt::AlignVCenter
                                       : Qt::AlignLeft | Qt::AlignVCenter);
    }
    return {};
}

int TableModel::digitsOf(std::size_t column) const {
    return std::min(kSignificantDigits, table_->columns().at(column).significantDigits);
}

QString TableModel::cellText(std::size_t row, std::size_t column) const {
    const Table::Cell& cell = table_->rows().at(row).at(column);
    const double* number = std::get_if<double>(&cell);
    if (number == nullptr || std::isnan(*number) || wholeNumbers_[column]) {
        return QString::fromStdString(table_->displayText(row, column));
    }
    return QString::fromStdString(significantNumberText(*number, digitsOf(column)));
}

QVariant TableModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (!table_ || orientation != Qt::Horizontal || section < 0 || section >= columnCount()) {
        return {};
    }
    const auto column = static_cast<std::size_t>(section);
    if (role == Qt::DisplayRole) {
        return QString::fromStdString(table_->columns()[column].header);
    }
    if (role == Qt::ToolTipRole && table_->isNumericColumn(column)) {
        if (wholeNumbers_[column]) {
            return QStringLiteral("whole numbers, as in the exports");
        }
        return QStringLiteral("%1 significant digits here; the CSV and Markdown exports keep %2")
            .arg(digitsOf(column))
            .arg(table_->columns()[column].significantDigits);
    }
    return {};
}

} // namespace vgyro::ui
