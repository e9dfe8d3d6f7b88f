// read_xy_csv: two numeric columns of a CSV file with a header row (a sweep's results table).
#include <fmt/core.h>

#include <cerrno>
#include <cmath>
#include <tuple>
#include <cstdlib>
#include <sstream>

#include "demcal/calib/fit.hpp"
#include "demcal/io/atomic_file.hpp"
#include "demcal/io/diagnostics.hpp"

namespace demcal::calib {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

/// Split one line at `sep`, honouring "double quotes" ("" inside quotes is a literal quote).
std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> cells;
  std::string cell;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cell += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == sep) {
      cells.push_back(trim(cell));
      cell.clear();
    } else {
      cell += c;
    }
  }
  cells.push_back(trim(cell));
  return cells;
}

/// "theta [deg]" -> {"theta", "deg"}; "mu" -> {"mu", ""}.
std::pair<std::string, std::string> name_and_unit(const std::string& header) {
  const auto open = header.find('[');
  const auto close = header.rfind(']');
  if (open == std::string::npos || close == std::string::npos || close < open) return {header, ""};
  return {trim(header.substr(0, open)), trim(header.substr(open + 1, close - open - 1))};
}

bool parse_number(const std::string& s, double* v) {
  if (s.empty()) return false;
  errno = 0;
  char* end = nullptr;
  *v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && errno != ERANGE && std::isfinite(*v);
}

/// What a cell that is not a number was meant as, for the message: a decimal comma is the likely
/// slip of a spreadsheet set to a European locale.
std::string number_expected(const std::string& cell) {
  std::string dotted = cell;
  for (char& c : dotted) c = c == ',' ? '.' : c;
  double v = 0;
  if (dotted != cell && parse_number(dotted, &v)) return fmt::format("a number with a decimal point ({})", dotted);
  return "a number";
}

}  // namespace

XYData read_xy_csv_string(const std::string& text, const std::string& x_column, const std::string& y_column,
                          const std::string& file) {
  io::Diagnostics d;
  // A spreadsheet's "CSV UTF-8" starts with a byte-order mark, which would join the first name.
  std::istringstream in(text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? text.substr(3) : text);
  std::string line;
  int line_no = 0, header_line = 0;
  std::vector<std::string> header;
  char sep = ',';
  XYData out;
  int xi = -1, yi = -1;
  std::vector<std::string> names;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    if (header_line == 0) {
      header_line = line_no;
      if (t.find(',') == std::string::npos) sep = t.find(';') != std::string::npos ? ';' : '\t';
      header = split(t, sep);
      for (const auto& h : header) names.push_back(name_and_unit(h).first);
      auto find = [&](const std::string& want) -> int {
        for (std::size_t i = 0; i < header.size(); ++i)
          if (header[i] == want || names[i] == want) return static_cast<int>(i);
        double num = 0;
        if (parse_number(want, &num) && num >= 1 && num <= header.size() && num == std::floor(num))
          return static_cast<int>(num) - 1;
        return -1;
      };
      std::string available;
      for (const auto& h : header) available += (available.empty() ? "" : ", ") + ("\"" + h + "\"");
      xi = find(x_column);
      yi = find(y_column);
      if (xi < 0) d.error(file, line_no, "header", "", x_column, "a column name or number among " + available);
      if (yi < 0) d.error(file, line_no, "header", "", y_column, "a column name or number among " + available);
      if (xi < 0 || yi < 0) break;
      std::tie(out.x_name, out.x_unit) = name_and_unit(header[xi]);
      std::tie(out.y_name, out.y_unit) = name_and_unit(header[yi]);
      continue;
    }
    const auto cells = split(t, sep);
    double xv = 0, yv = 0;
    bool ok = true;
    // More cells than names: a decimal comma splits "0,5" in two, and every later cell is read
    // from the wrong column; refused rather than read shifted.
    if (cells.size() > header.size()) {
      d.error(file, line_no, "row", "", fmt::format("{} cells", cells.size()),
              fmt::format("{} cells, as the header on line {} has{}", header.size(), header_line,
                          sep == ',' ? " (a decimal comma? write 0.5, or separate the cells with ';')" : ""));
      continue;
    }
    for (auto [index, value] : {std::pair{xi, &xv}, {yi, &yv}}) {
      if (index >= static_cast<int>(cells.size())) {
        d.error(file, line_no, "row", names[index], fmt::format("{} cells", cells.size()),
                fmt::format("at least {} cells (header has {})", index + 1, header.size()));
        ok = false;
      } else if (!parse_number(cells[index], value)) {
        d.error(file, line_no, "row", names[index], "\"" + cells[index] + "\"", number_expected(cells[index]));
        ok = false;
      }
    }
    if (ok) {
      out.x.push_back(xv);
      out.y.push_back(yv);
      out.lines.push_back(line_no);
    }
  }
  if (header_line == 0) d.error(file, 0, "header", "", "nothing", "a header row naming the columns");
  else if (!d.has_errors() && out.x.empty())
    d.error(file, line_no, "row", "", "no data rows", "at least one row of numbers after the header");
  if (d.has_errors()) throw io::InputError(d);
  return out;
}

XYData read_xy_csv(const std::string& path, const std::string& x_column, const std::string& y_column) {
  std::string text;
  try {
    text = io::read_file(path);
  } catch (const std::exception& e) {
    io::Diagnostics d;
    d.error(path, 0, "file", "", e.what(), "a readable CSV file (a header row, then rows of numbers)");
    throw io::InputError(d);
  }
  return read_xy_csv_string(text, x_column, y_column, path);
}

}  // namespace demcal::calib
