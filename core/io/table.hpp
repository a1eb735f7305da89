#pragma once
// A report table (statistics, sweeps, Bode data) with three renderings: aligned text for
// terminals, CSV for other programs and Markdown for documents.

#include <ostream>
#include <string>
#include <variant>
#include <vector>

namespace vgyro {

class Table {
public:
    // A number that does not exist, with the reason the text renderings show instead (e.g.
    // "> Nyquist", "n/a"); CSV leaves the field empty. A column of numbers and NoValues
    // stays numeric.
    struct NoValue {
        std::string shown;
    };
    // A cell holds text, a number or NoValue; NaN means "no value" shown as "-".
    using Cell = std::variant<std::string, double, NoValue>;

    struct Column {
        std::string header;        // carries the unit, e.g. "1-sigma error [deg/s]"
        int significantDigits = 6; // used for every number in this column, 1..17
    };

    // Throws std::invalid_argument for no columns, a bad digit count or multi-line text.
    Table(std::string title, std::vector<Column> columns);

    // Provenance shown with the table, e.g. "source: sim seed=7" (written without "# ").
    void addComment(std::string line);
    // Throws std::invalid_argument unless there is one cell per column.
    void addRow(std::vector<Cell> cells);

    const std::string& title() const { return title_; }
    const std::vector<Column>& columns() const { return columns_; }
    const std::vector<std::vector<Cell>>& rows() const { return rows_; }
    const std::vector<std::string>& comments() const { return comments_; }
    // A cell as the aligned rendering shows it (the column's digits, NaN as "-", NoValue as
    // its text).
    // Throws std::out_of_range outside the table.
    std::string displayText(std::size_t row, std::size_t column) const;
    bool isNumericColumn(std::size_t column) const;

    // Title, "# " comment lines, then the header underlined with dashes; numbers are
    // right-aligned, text left-aligned, NaN shows as "-".
    void writeAligned(std::ostream& out) const;
    // "# " title and comment lines, header row, rows; RFC 4180 quoting, numbers with 17
    // significant digits (%.17g: they read back as the same double), NaN and NoValue as
    // empty fields.
    void writeCsv(std::ostream& out) const;
    // "### title", the comments as a list, then a pipe table aligned like writeAligned.
    void writeMarkdown(std::ostream& out) const;

private:
    // Text: the column's digits, NaN as "-"; Csv: round-trip digits, no value as "".
    enum class Rendering { Text, Csv };
    static constexpr int kRoundTripDigits = 17;
    std::string cellText(const Cell& cell, std::size_t column, Rendering rendering) const;
    static bool isNumberCell(const Cell& cell);
    // Display text of every cell, row by row, with NaN as "-".
    std::vector<std::vector<std::string>> displayTexts() const;
    // Display width of each column: the widest of header and cells.
    std::vector<std::size_t> columnWidths(const std::vector<std::vector<std::string>>& texts) const;

    std::string title_;
    std::vector<Column> columns_;
    std::vector<std::vector<Cell>> rows_;
    std::vector<std::string> comments_;
};

} // namespace vgyro
