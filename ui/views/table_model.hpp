#pragma once
// A read-only Qt model over an Table (statistics, sweeps): the same columns, digits and
// units as the CLI and the CSV exports, numbers right-aligned.

#include "core/io/table.hpp"

#include <QAbstractTableModel>
#include <optional>

namespace vgyro::ui {

class TableModel : public QAbstractTableModel {
    Q_OBJECT
public:
    explicit TableModel(QObject* parent = nullptr);

    void setTable(Table table);
    void clear();
    // The table shown, if any (for exports).
    const std::optional<Table>& table() const { return table_; }

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;

private:
    std::optional<Table> table_;
};

} // namespace vgyro::ui
