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

bool sameCell(const Table::Cell& a, const Table::Cell& b) {
    if (a.index() != b.index()) {
        return false;
    }
    if (const double* x = std::get_if<double>(&a)) {
        const double y = std::get<double>(b);
        return *x == y || (std::isnan(*x) && std::isnan(y));
    }
    if (const auto* text = std::get_if<std::string>(&a)) {
        return *text == std::get<std::string>(b);
    }
    return std::get<Table::NoValue>(a).shown == std::get<Table::NoValue>(b).shown;
}

bool sameColumn(const Table::Column& a, const Table::Column& b) {
    return a.header == b.header && a.significantDigits == b.significantDigits;
}

} // namespace

void TableModel::setTable(Table table) {
    std::vector<bool> wholeNumbers(table.columns().size(), false);
    for (std::size_t c = 0; c < table.columns().size(); ++c) {
        wholeNumbers[c] = holdsWholeNumbers(table, c);
    }
    const bool sameShape = table_ && table_->columns().size() == table.columns().size() &&
                           table_->rows().size() == table.rows().size();
    if (!sameShape) {
        beginResetModel();
        table_ = std::move(table);
        wholeNumbers_ = std::move(wholeNumbers);
        endResetModel();
        return;
    }
    // Same rows and columns (a new q_omega): keep the view's selection and scrolling, and
    // tell it only what changed (the direct model's row), so that it measures and paints that.
    int top = rowCount();
    int bottom = -1;
    int left = columnCount();
    int right = -1;
    bool headersChanged = false;
    for (std::size_t c = 0; c < table.columns().size(); ++c) {
        const bool columnChanged = wholeNumbers[c] != wholeNumbers_[c] ||
                                   !sameColumn(table.columns()[c], table_->columns()[c]);
        headersChanged = headersChanged || columnChanged;
        for (std::size_t r = 0; r < table.rows().size(); ++r) {
            if (columnChanged || !sameCell(table.rows()[r][c], table_->rows()[r][c])) {
                top = std::min(top, static_cast<int>(r));
                bottom = std::max(bottom, static_cast<int>(r));
                left = std::min(left, static_cast<int>(c));
                right = std::max(right, static_cast<int>(c));
            }
        }
    }
    table_ = std::move(table);
    wholeNumbers_ = std::move(wholeNumbers);
    if (bottom >= 0) {
        emit dataChanged(index(top, left), index(bottom, right));
    }
    if (headersChanged) {
        emit headerDataChanged(Qt::Horizontal, 0, columnCount() - 1);
    }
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
