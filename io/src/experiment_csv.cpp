// The recording CSV of an experiment (experiment.hpp): a header of "name [unit]" cells, then one
// row of numbers per frame (time series) or per trial or profile point. Blank lines and lines
// starting with '#' are skipped; cells may be quoted, as spreadsheets write them; a UTF-8 byte order
// mark and CRLF line ends are accepted. Values are converted to SI with the unit of their column.
#include <algorithm>
#include <charconv>
#include <fstream>

#include "experiment_internal.hpp"

namespace demcal::io::experiment_detail {

namespace {

/// A cell without surrounding blanks, and without the double quotes a spreadsheet may put around it.
std::string_view cell_text(std::string_view s) {
  s = trim(s);
  if (s.size() >= 2 && s.front() == '"' && s.back() == '"') s = trim(s.substr(1, s.size() - 2));
  return s;
}

/// The dimension a unit belongs to (for an extra column the kind does not define), or nullopt.
std::optional<Dimension> dimension_of_unit(std::string_view unit) {
  for (Dimension d : {Dimension::length, Dimension::time, Dimension::angle, Dimension::velocity,
                      Dimension::angular_velocity, Dimension::mass, Dimension::force,
                      Dimension::acceleration, Dimension::energy, Dimension::pressure,
                      Dimension::density, Dimension::surface_energy, Dimension::energy_density,
                      Dimension::inertia, Dimension::viscosity, Dimension::fraction})
    if (unit_factor(unit, d)) return d;
  return std::nullopt;
}

/// The recording CSV: header "name [unit], ...", then one row of numbers per frame or trial.
class CsvReader {
 public:
  CsvReader(Diagnostics& diag, const std::filesystem::path& path, const KindSpec& kind,
            const std::string& time_column)
      : diag_(diag), path_(path), file_(path.string()), kind_(kind), time_column_(time_column) {}

  std::vector<RecordingColumn> read() {
    std::ifstream in(path_, std::ios::binary);
    std::string line;
    int n = 0;
    bool header_seen = false;
    std::vector<double> factors;
    std::vector<bool> keep;
    while (std::getline(in, line)) {
      ++n;
      std::string_view l = line;
      if (n == 1 && l.substr(0, 3) == "\xEF\xBB\xBF") l.remove_prefix(3);  // UTF-8 byte order mark
      l = trim(l);
      if (l.empty() || l.front() == '#') continue;  // blank lines and comments
      if (!header_seen) {
        header_seen = true;
        header_line_ = n;
        if (!read_header(l, factors, keep)) return {};
        continue;
      }
      read_row(l, n, factors, keep);
    }
    if (!header_seen) {
      diag().error(file_, 0, "header", "", "an empty file", "a header row \"t [s], z [mm]\"");
      return {};
    }
    check_rows();
    return std::move(columns_);
  }

 private:
  Diagnostics& diag() { return diag_; }

  /// Reads the header; false when a required column is missing or unusable (rows are then skipped).
  bool read_header(std::string_view l, std::vector<double>& factors, std::vector<bool>& keep) {
    bool ok = true;
    for (std::string_view cell : split_commas(l)) {
      RecordingColumn c;
      const auto open = cell.find('[');
      c.name = std::string(trim(cell.substr(0, open)));
      if (open != std::string_view::npos) {
        const auto close = cell.find(']', open);
        if (close == std::string_view::npos || !trim(cell.substr(close + 1)).empty()) {
          diag().error(file_, header_line_, "header", c.name, quote(cell), "NAME [UNIT], e.g. 'z [mm]'");
          ok = false;
        } else {
          c.unit = std::string(trim(cell.substr(open + 1, close - open - 1)));
        }
      }
      for (const auto& other : columns_)
        if (other.name == c.name) {
          diag().error(file_, header_line_, "header", c.name, quote(cell), "each column name once");
          ok = false;
        }
      const ColumnSpec* spec = column_spec(c.name);
      double factor = 1.0;
      bool use = true;
      if (spec) {
        c.dimension = spec->dimension;
        if (c.unit.empty()) {
          diag().error(file_, header_line_, "header", c.name, quote(cell) + " without a unit",
                       "'" + c.name + " [UNIT]' with UNIT " + expected_units(c.dimension));
          ok = false;
        } else if (auto f = unit_factor(c.unit, c.dimension)) {
          factor = *f;
        } else {
          const ParsedValue p = parse_scalar("1 " + c.unit, c.dimension);
          diag().error(file_, header_line_, "header", c.name, quote(cell) + " (" + p.problem + ")",
                       p.expected + " for the " + std::string(kind_.kind) + " column '" + c.name + "'");
          ok = false;
        }
      } else if (auto d = dimension_of_unit(c.unit); d && !c.unit.empty()) {
        c.dimension = *d;  // an extra column (a tracker's x, a vz): kept, in SI
        factor = *unit_factor(c.unit, *d);
      } else {
        diag().warning(file_, header_line_, "header", c.name,
                       quote(cell) + ", a column without a known unit (ignored)",
                       "the columns of a " + std::string(kind_.kind) + " recording (" +
                           join_names(required_names()) + ")");
        use = false;
      }
      factors.push_back(factor);
      keep.push_back(use);
      columns_.push_back(std::move(c));
    }
    for (const auto& s : kind_.columns) {
      if (!s.required) continue;
      const std::string name = s.name ? s.name : time_column_;
      bool found = false;
      for (const auto& c : columns_) found = found || c.name == name;
      if (!found) {
        diag().error(file_, header_line_, "header", name, "no column '" + name + "'",
                     "the columns of a " + std::string(kind_.kind) + " recording: " +
                         join_names(required_names()));
        ok = false;
      }
    }
    if (!ok) return false;
    // Ignored columns leave the list (their values are not SI).
    std::vector<RecordingColumn> kept;
    for (std::size_t i = 0; i < columns_.size(); ++i)
      if (keep[i]) kept.push_back(std::move(columns_[i]));
    columns_ = std::move(kept);
    return true;
  }

  void read_row(std::string_view l, int n, const std::vector<double>& factors,
                const std::vector<bool>& keep) {
    ++data_lines_;
    const auto cells = split_commas(l);
    if (cells.size() != factors.size()) {
      diag().error(file_, n, "row", "", std::to_string(cells.size()) + " values",
                   std::to_string(factors.size()) + " values, one per header column");
      return;
    }
    std::vector<double> row;
    bool ok = true;
    for (std::size_t i = 0, k = 0; i < cells.size(); ++i) {
      if (!keep[i]) continue;
      const auto v = parse_cell(cells[i]);
      if (!v) {
        diag().error(file_, n, "row", columns_[k].name, quote(cells[i]),
                     "a finite number in " + (columns_[k].unit.empty() ? "SI" : columns_[k].unit));
        ok = false;
      }
      row.push_back(v.value_or(0.0) * factors[i]);
      ++k;
    }
    if (!ok) return;
    for (std::size_t k = 0; k < row.size(); ++k) columns_[k].values.push_back(row[k]);
    lines_.push_back(n);
  }

  void check_rows() {
    const std::size_t rows = lines_.size();
    if (data_lines_ == 0) {
      diag().error(file_, header_line_, "row", "", "a header without data rows",
                   "one row of values per " + std::string(kind_.time_series ? "frame" : "trial or point"));
      return;
    }
    if (kind_.time_series) {
      const RecordingColumn* t = find(time_column_);
      for (std::size_t i = 1; t && i < rows; ++i)
        if (!(t->values[i] > t->values[i - 1]))
          diag().error(file_, lines_[i], "row", t->name, format_scalar(t->values[i], Dimension::time),
                       "a time after the previous row's " +
                           format_scalar(t->values[i - 1], Dimension::time) + " (line " +
                           std::to_string(lines_[i - 1]) + "): time strictly increasing");
      if (rows < kMinTimeSeriesFrames)
        diag().error(file_, header_line_, "row", "", std::to_string(rows) + " frames",
                     "at least " + std::to_string(kMinTimeSeriesFrames) + " frames in a " +
                         std::string(kind_.kind) + " recording");
    }
    if (std::string_view(kind_.kind) == "drop-series") {
      if (rows < kMinDropSeriesRows)
        diag().error(file_, header_line_, "row", "", std::to_string(rows) + " trials",
                     "at least " + std::to_string(kMinDropSeriesRows) + " rows in a drop-series");
      const RecordingColumn* H = find("drop_height");
      const RecordingColumn* h = find("rebound_height");
      for (std::size_t i = 0; H && h && i < rows; ++i) {
        if (!(H->values[i] > 0.0))
          diag().error(file_, lines_[i], "row", "drop_height",
                       format_scalar(H->values[i], Dimension::length), "a drop height > 0");
        else if (!(h->values[i] >= 0.0) || !(h->values[i] < H->values[i]))
          diag().error(file_, lines_[i], "row", "rebound_height",
                       format_scalar(h->values[i], Dimension::length),
                       "a rebound height in [0, drop height " +
                           format_scalar(H->values[i], Dimension::length) + ")");
      }
    }
  }

  const ColumnSpec* column_spec(const std::string& name) const {
    for (const auto& s : kind_.columns)
      if (s.name ? name == s.name : name == time_column_) return &s;
    return nullptr;
  }
  const RecordingColumn* find(const std::string& name) const {
    for (const auto& c : columns_)
      if (c.name == name) return &c;
    return nullptr;
  }
  std::vector<std::string> required_names() const {
    std::vector<std::string> names;
    for (const auto& s : kind_.columns)
      names.push_back((s.name ? std::string(s.name) : time_column_) + " [" +
                      std::string(dimension_name(s.dimension)) + "]" + (s.required ? "" : " (optional)"));
    return names;
  }
  static std::string expected_units(Dimension d) { return "a " + std::string(dimension_name(d)) + " unit (" + accepted_units(d) + ")"; }

  Diagnostics& diag_;
  std::filesystem::path path_;
  std::string file_;
  const KindSpec& kind_;
  const std::string& time_column_;
  int header_line_ = 0;
  std::vector<RecordingColumn> columns_;
  std::vector<int> lines_;  ///< file line of each data row kept
  int data_lines_ = 0;      ///< data lines seen, kept or not
};

}  // namespace

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split_commas(std::string_view line) {
  std::vector<std::string_view> cells;
  for (;;) {
    const auto comma = line.find(',');
    cells.push_back(cell_text(line.substr(0, comma)));
    if (comma == std::string_view::npos) return cells;
    line.remove_prefix(comma + 1);
  }
}

std::optional<double> parse_cell(std::string_view cell) {
  if (!cell.empty() && cell.front() == '+') cell.remove_prefix(1);
  double v = 0.0;
  const auto r = std::from_chars(cell.data(), cell.data() + cell.size(), v);
  if (cell.empty() || r.ec != std::errc() || r.ptr != cell.data() + cell.size() || !std::isfinite(v))
    return std::nullopt;
  return v;
}

std::vector<RecordingColumn> read_recording_csv(const std::filesystem::path& path, const KindSpec& kind,
                                                const std::string& time_column, Diagnostics& diag) {
  return CsvReader(diag, path, kind, time_column).read();
}

}  // namespace demcal::io::experiment_detail
