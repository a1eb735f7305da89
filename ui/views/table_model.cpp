#include "ui/views/table_model.hpp"

namespace vgyro::ui {

TableModel::TableModel(QObject* parent)
    : QAbstractTableModel(parent) {}

void TableModel::setTable(Table table) {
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
        return QString::fromStdString(table_->displayText(row, column));
    }
    if (role == Qt::TextAlignmentRole) {
        return QVariant::fromValue(table_->isNumericColumn(column)
                                       ? Qt::AlignRight | Qt::AlignVCenter
                                       : Qt::AlignLeft | Qt::AlignVCenter);
    }
    return {};
}

QVariant TableModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (!table_ || role != Qt::DisplayRole || orientation != Qt::Horizontal) {
        return {};
    }
    return QString::fromStdString(table_->columns().at(static_cast<std::size_t>(section)).header);
}

} // namespace vgyro::ui
