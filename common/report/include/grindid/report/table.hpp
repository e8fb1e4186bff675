// A report table as data, so the same rows become text, CSV, JSON and HTML without drift.
#pragma once

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace grindid::report {

// Empty (missing), number, integer, text or yes/no.
using Cell = std::variant<std::monostate, double, std::int64_t, std::string, bool>;

struct Column {
  std::string key;     // machine name: CSV header, JSON member
  std::string header;  // human heading for text and HTML
  int digits = 5;      // significant digits in text and HTML (CSV/JSON keep full precision)
  int decimals = -1;   // when >= 0: fixed decimals instead of significant digits
};

struct Table {
  std::string name;   // file stem, e.g. "settled"
  std::string title;  // heading
  std::string note;   // how the numbers were obtained (shown under the table)
  std::vector<Column> columns;
  std::vector<std::vector<Cell>> rows;

  // Appends a row; throws std::logic_error when its size differs from the columns'.
  void add_row(std::vector<Cell> row);
  // Index of the column with this key; throws std::out_of_range when absent.
  std::size_t column_index(const std::string& key) const;
};

// A number as a cell: non-finite values become missing cells.
Cell number(double value);

// Human form of one cell ("" for missing) with significant digits (or fixed decimals >= 0).
std::string format_cell(const Cell& cell, int digits, int decimals = -1);

std::string render_text(const Table& table);  // aligned columns, title and note
std::string render_csv(const Table& table);   // RFC 4180 quoting, header = keys
std::string render_json(
    const Table& table);  // {"name","title","note","columns","rows":[{key: value}]}
std::string render_html(const Table& table);  // <table> with escaped text

std::string html_escape(const std::string& text);
std::string json_escape(const std::string& text);  // without the surrounding quotes

}  // namespace grindid::report
