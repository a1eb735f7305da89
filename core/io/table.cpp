#include "core/io/table.hpp"

#include "core/io/text_format.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vgyro {
namespace {

// Width on a terminal: UTF-8 continuation bytes take no column, so units such as "°/s"
// keep the table aligned.
std::size_t displayWidth(const std::string& text) {
    return static_cast<std::size_t>(std::count_if(text.begin(), text.end(), [](char c) {
        return (static_cast<unsigned char>(c) & 0xC0U) != 0x80U;
    }));
}

std::string padded(const std::string& text, std::size_t width, bool alignRight) {
    const std::string padding(width - std::min(width, displayWidth(text)), ' ');
    return alignRight ? padding + text : text + padding;
}

void writeTrimmedLine(std::ostream& out, std::string line) {
    line.erase(line.find_last_not_of(' ') + 1);
    out << line << '\n';
}

std::string markdownEscaped(const std::string& text) {
    std::string escaped;
    for (const char c : text) {
        if (c == '|') {
            escaped += '\\';
        }
        escaped += c;
    }
    return escaped;
}

} // namespace

Table::Table(std::string title, std::vector<Column> columns)
    : title_(std::move(title))
    , columns_(std::move(columns)) {
    requireSingleLine(title_, "table title");
    if (columns_.empty()) {
        throw std::invalid_argument("table '" + title_ + "' needs at least one column");
    }
    for (const Column& column : columns_) {
        requireSingleLine(column.header, "column header");
        // Reject bad precision now rather than when the table is printed.
        significantNumberText(0.0, column.significantDigits);
    }
}

void Table::addComment(std::string line) {
    requireSingleLine(line, "table comment");
    comments_.push_back(std::move(line));
}

void Table::addRow(std::vector<Cell> cells) {
    if (cells.size() != columns_.size()) {
        throw std::invalid_argument("table '" + title_ + "' has " +
                                    std::to_string(columns_.size()) + " columns, row has " +
                                    std::to_string(cells.size()) + " cells");
    }
    for (const Cell& cell : cells) {
        if (const auto* text = std::get_if<std::string>(&cell)) {
            requireSingleLine(*text, "table cell");
        } else if (const auto* none = std::get_if<NoValue>(&cell)) {
            requireSingleLine(none->shown, "table cell");
        }
    }
    rows_.push_back(std::move(cells));
}

std::string Table::cellText(const Cell& cell, std::size_t column, Rendering rendering) const {
    if (const auto* text = std::get_if<std::string>(&cell)) {
        return *text;
    }
    if (const auto* none = std::get_if<NoValue>(&cell)) {
        return rendering == Rendering::Text ? none->shown : "";
    }
    const double value = std::get<double>(cell);
    if (std::isnan(value)) {
        return rendering == Rendering::Text ? "-" : "";
    }
    return significantNumberText(value, rendering == Rendering::Text
                                            ? columns_[column].significantDigits
                                            : kRoundTripDigits);
}

bool Table::isNumberCell(const Cell& cell) {
    return !std::holds_alternative<std::string>(cell);
}

bool Table::isNumericColumn(std::size_t column) const {
    return !rows_.empty() && std::all_of(rows_.begin(), rows_.end(), [column](const auto& row) {
        return isNumberCell(row[column]);
    });
}

std::string Table::displayText(std::size_t row, std::size_t column) const {
    return cellText(rows_.at(row).at(column), column, Rendering::Text);
}

std::vector<std::vector<std::string>> Table::displayTexts() const {
    std::vector<std::vector<std::string>> texts;
    texts.reserve(rows_.size());
    for (const auto& row : rows_) {
        std::vector<std::string>& line = texts.emplace_back();
        for (std::size_t c = 0; c < row.size(); ++c) {
            line.push_back(cellText(row[c], c, Rendering::Text));
        }
    }
    return texts;
}

std::vector<std::size_t>
Table::columnWidths(const std::vector<std::vector<std::string>>& texts) const {
    std::vector<std::size_t> widths;
    for (const Column& column : columns_) {
        widths.push_back(displayWidth(column.header));
    }
    for (const auto& line : texts) {
        for (std::size_t c = 0; c < line.size(); ++c) {
            widths[c] = std::max(widths[c], displayWidth(line[c]));
        }
    }
    return widths;
}

void Table::writeAligned(std::ostream& out) const {
    const auto texts = displayTexts();
    const auto widths = columnWidths(texts);
    if (!title_.empty()) {
        out << title_ << '\n';
    }
    for (const std::string& comment : comments_) {
        out << "# " << comment << '\n';
    }
    std::string header;
    std::string underline;
    for (std::size_t c = 0; c < columns_.size(); ++c) {
        const std::string separator = c == 0 ? "" : "  ";
        header += separator + padded(columns_[c].header, widths[c], isNumericColumn(c));
        underline += separator + std::string(widths[c], '-');
    }
    writeTrimmedLine(out, header);
    out << underline << '\n';
    for (std::size_t r = 0; r < rows_.size(); ++r) {
        std::string line;
        for (std::size_t c = 0; c < columns_.size(); ++c) {
            const bool isNumber = isNumberCell(rows_[r][c]);
            line += (c == 0 ? "" : "  ") + padded(texts[r][c], widths[c], isNumber);
        }
        writeTrimmedLine(out, line);
    }
}

void Table::writeCsv(std::ostream& out) const {
    if (!title_.empty()) {
        out << "# " << title_ << '\n';
    }
    for (const std::string& comment : comments_) {
        out << "# " << comment << '\n';
    }
    for (std::size_t c = 0; c < columns_.size(); ++c) {
        out << (c == 0 ? "" : ",") << csvField(columns_[c].header);
    }
    out << '\n';
    for (const auto& row : rows_) {
        for (std::size_t c = 0; c < row.size(); ++c) {
            out << (c == 0 ? "" : ",") << csvField(cellText(row[c], c, Rendering::Csv));
        }
        out << '\n';
    }
}

void Table::writeMarkdown(std::ostream& out) const {
    auto texts = displayTexts();
    for (auto& line : texts) {
        for (std::string& text : line) {
            text = markdownEscaped(text);
        }
    }
    std::vector<std::string> headers;
    for (const Column& column : columns_) {
        headers.push_back(markdownEscaped(column.header));
    }
    std::vector<std::size_t> widths = columnWidths(texts);
    for (std::size_t c = 0; c < headers.size(); ++c) {
        widths[c] = std::max(widths[c], displayWidth(headers[c]));
    }

    if (!title_.empty()) {
        out << "### " << title_ << "\n\n";
    }
    for (const std::string& comment : comments_) {
        out << "- " << comment << '\n';
    }
    if (!comments_.empty()) {
        out << '\n';
    }
    std::string header = "|";
    std::string rule = "|";
    for (std::size_t c = 0; c < columns_.size(); ++c) {
        const bool numeric = isNumericColumn(c);
        header += ' ' + padded(headers[c], widths[c], numeric) + " |";
        rule += numeric ? std::string(widths[c] + 1, '-') + ":|"
                        : ':' + std::string(widths[c] + 1, '-') + '|';
    }
    out << header << '\n' << rule << '\n';
    for (std::size_t r = 0; r < rows_.size(); ++r) {
        std::string line = "|";
        for (std::size_t c = 0; c < columns_.size(); ++c) {
            const bool isNumber = isNumberCell(rows_[r][c]);
            line += ' ' + padded(texts[r][c], widths[c], isNumber) + " |";
        }
        out << line << '\n';
    }
}

} // namespace vgyro
