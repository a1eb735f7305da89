#pragma once
// A read-only Qt model over an Table (statistics, sweeps): the same columns and units as the
// CLI and the CSV exports, numbers right-aligned. Numbers show kSignificantDigits significant
// digits (or fewer when the column has fewer), so that one table does not mix 6 and 4; a
// column of whole numbers (sample counts, q_omega decades) shows them as the table does. The
// header's tool tip says which.

#include "core/io/table.hpp"

#include <QAbstractTableModel>
#include <optional>
#include <vector>

namespace vgyro::ui {

class TableModel : public QAbstractTableModel {
    Q_OBJECT
public:
    static constexpr int kSignificantDigits = 4;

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
    QString cellText(std::size_t row, std::size_t column) const;
    int digitsOf(std::size_t column) const;

    std::optional<Table> table_;
    std::vector<bool> wholeNumbers_; // per column: every number in it is a whole number
};

} // namespace vgyro::ui
