#include "grindid/report/table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace grindid::report {
namespace {

std::string format_double(double value, int digits) {
  if (!std::isfinite(value)) return "";
  char buffer[64];
  const double magnitude = std::fabs(value);
  // Plain notation for ordinary magnitudes reads better in a table; exponent for the rest.
  if (value == 0.0 || (magnitude >= 1e-3 && magnitude < 1e6)) {
    const int integer_digits =
        magnitude >= 1.0 ? static_cast<int>(std::floor(std::log10(magnitude))) + 1 : 0;
    int decimals = std::max(0, digits - integer_digits);
    if (magnitude > 0.0 && magnitude < 1.0) {
      decimals = digits - 1 - static_cast<int>(std::floor(std::log10(magnitude)));
    }
    std::snprintf(buffer, sizeof buffer, "%.*f", std::min(decimals, 12), value);
  } else {
    std::snprintf(buffer, sizeof buffer, "%.*e", std::max(digits - 1, 0), value);
  }
  return buffer;
}

std::string full_precision(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string machine_form(const Cell& cell) {
  if (const auto* d = std::get_if<double>(&cell))
    return std::isfinite(*d) ? full_precision(*d) : "";
  if (const auto* i = std::get_if<std::int64_t>(&cell)) return std::to_string(*i);
  if (const auto* s = std::get_if<std::string>(&cell)) return *s;
  if (const auto* b = std::get_if<bool>(&cell)) return *b ? "true" : "false";
  return "";
}

std::string json_value(const Cell& cell) {
  if (const auto* d = std::get_if<double>(&cell))
    return std::isfinite(*d) ? full_precision(*d) : "null";
  if (const auto* i = std::get_if<std::int64_t>(&cell)) return std::to_string(*i);
  if (const auto* s = std::get_if<std::string>(&cell)) return "\"" + json_escape(*s) + "\"";
  if (const auto* b = std::get_if<bool>(&cell)) return *b ? "true" : "false";
  return "null";
}

bool is_numeric(const Cell& cell) {
  return std::holds_alternative<double>(cell) || std::holds_alternative<std::int64_t>(cell);
}

}  // namespace

void Table::add_row(std::vector<Cell> row) {
  if (row.size() != columns.size()) {
    throw std::logic_error("table " + name + ": row has " + std::to_string(row.size()) +
                           " cells, expected " + std::to_string(columns.size()));
  }
  rows.push_back(std::move(row));
}

std::size_t Table::column_index(const std::string& key) const {
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i].key == key) return i;
  }
  throw std::out_of_range("table " + name + " has no column '" + key + "'");
}

Cell number(double value) {
  if (!std::isfinite(value)) return std::monostate{};
  return value;
}

std::string format_cell(const Cell& cell, int digits, int decimals) {
  if (const auto* d = std::get_if<double>(&cell)) {
    if (decimals >= 0 && std::isfinite(*d)) {
      char buffer[64];
      std::snprintf(buffer, sizeof buffer, "%.*f", decimals, *d);
      return buffer;
    }
    return format_double(*d, digits);
  }
  if (const auto* b = std::get_if<bool>(&cell)) return *b ? "yes" : "no";
  return machine_form(cell);
}

std::string render_text(const Table& table) {
  const std::size_t ncol = table.columns.size();
  std::vector<std::vector<std::string>> cells;
  std::vector<std::size_t> width(ncol, 0);
  std::vector<bool> right_align(ncol, false);
  for (std::size_t c = 0; c < ncol; ++c) width[c] = table.columns[c].header.size();
  for (const auto& row : table.rows) {
    std::vector<std::string> text(ncol);
    for (std::size_t c = 0; c < ncol; ++c) {
      text[c] = format_cell(row[c], table.columns[c].digits, table.columns[c].decimals);
      width[c] = std::max(width[c], text[c].size());
      if (is_numeric(row[c])) right_align[c] = true;
    }
    cells.push_back(std::move(text));
  }
  std::ostringstream out;
  out << table.title << "\n";
  auto emit = [&](const std::vector<std::string>& text) {
    std::string line;
    for (std::size_t c = 0; c < ncol; ++c) {
      const std::size_t pad = width[c] - text[c].size();
      if (c > 0) line += "  ";
      line += right_align[c] ? std::string(pad, ' ') + text[c] : text[c] + std::string(pad, ' ');
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out << line << "\n";
  };
  std::vector<std::string> headers;
  for (const auto& column : table.columns) headers.push_back(column.header);
  emit(headers);
  std::size_t total = 0;
  for (std::size_t c = 0; c < ncol; ++c) total += width[c] + (c > 0 ? 2 : 0);
  out << std::string(total, '-') << "\n";
  for (const auto& text : cells) emit(text);
  if (!table.note.empty()) out << table.note << "\n";
  return out.str();
}

std::string render_csv(const Table& table) {
  std::ostringstream out;
  for (std::size_t c = 0; c < table.columns.size(); ++c) {
    out << (c > 0 ? "," : "") << csv_field(table.columns[c].key);
  }
  out << "\n";
  for (const auto& row : table.rows) {
    for (std::size_t c = 0; c < row.size(); ++c)
      out << (c > 0 ? "," : "") << csv_field(machine_form(row[c]));
    out << "\n";
  }
  return out.str();
}

std::string render_json(const Table& table) {
  std::ostringstream out;
  out << "{\"name\":\"" << json_escape(table.name) << "\",\"title\":\"" << json_escape(table.title)
      << "\",\"note\":\"" << json_escape(table.note) << "\",\"columns\":[";
  for (std::size_t c = 0; c < table.columns.size(); ++c) {
    out << (c > 0 ? "," : "") << "{\"key\":\"" << json_escape(table.columns[c].key)
        << "\",\"header\":\"" << json_escape(table.columns[c].header) << "\"}";
  }
  out << "],\"rows\":[";
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    out << (r > 0 ? ",\n" : "\n") << "{";
    for (std::size_t c = 0; c < table.columns.size(); ++c) {
      out << (c > 0 ? "," : "") << "\"" << json_escape(table.columns[c].key)
          << "\":" << json_value(table.rows[r][c]);
    }
    out << "}";
  }
  out << "\n]}\n";
  return out.str();
}

std::string render_html(const Table& table) {
  std::ostringstream out;
  out << "<table class=\"grid\">\n<caption>" << html_escape(table.title) << "</caption>\n<tr>";
  for (const auto& column : table.columns) out << "<th>" << html_escape(column.header) << "</th>";
  out << "</tr>\n";
  for (const auto& row : table.rows) {
    out << "<tr>";
    for (std::size_t c = 0; c < row.size(); ++c) {
      out << (is_numeric(row[c]) ? "<td class=\"num\">" : "<td>")
          << html_escape(format_cell(row[c], table.columns[c].digits, table.columns[c].decimals))
          << "</td>";
    }
    out << "</tr>\n";
  }
  out << "</table>\n";
  if (!table.note.empty()) out << "<p class=\"note\">" << html_escape(table.note) << "</p>\n";
  return out.str();
}

std::string html_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string json_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (unsigned char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (c < 0x20) {
          char buffer[8];
          std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
          out += buffer;
        } else {
          out += static_cast<char>(c);
        }
    }
  }
  return out;
}

}  // namespace grindid::report
