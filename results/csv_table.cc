#include "results/csv_table.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace fsdyn::results {

namespace {

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) out.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

bool parse_number(const std::string& s, double* out) {
  if (s.empty()) return false;
  char* end = nullptr;
  *out = std::strtod(s.c_str(), &end);
  return *end == '\0' && std::isfinite(*out);
}

}  // namespace

int CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return static_cast<int>(i);
  return -1;
}

std::optional<CsvTable> parse_csv(const std::string& text, const std::string& field, FieldViolations& v) {
  CsvTable t;
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  bool bad = false;
  auto fail = [&](const std::string& what) {
    v.add(field, "line " + std::to_string(line_no) + ": " + what);
    bad = true;
  };
  while (std::getline(in, line)) {
    ++line_no;
    const std::string s = trim(line);
    if (s.empty()) continue;
    if (s[0] == '#') {
      t.comments.push_back(trim(s.substr(1)));
      continue;
    }
    if (t.columns.empty()) {
      t.columns = split(s);
      for (const auto& c : t.columns)
        if (c.empty()) fail("empty column name in the header");
      continue;
    }
    const auto cells = split(s);
    if (cells.size() != t.columns.size()) {
      fail("has " + std::to_string(cells.size()) + " values, the header names " + std::to_string(t.columns.size()));
      continue;
    }
    std::vector<double> row(cells.size());
    bool ok = true;
    for (std::size_t i = 0; i < cells.size(); ++i)
      if (!parse_number(cells[i], &row[i])) {
        fail("column " + t.columns[i] + ": \"" + cells[i] + "\" is not a finite number");
        ok = false;
      }
    if (ok) t.rows.push_back(std::move(row));
  }
  if (t.columns.empty()) fail("no header line (column names) found");
  else if (t.rows.empty() && !bad) fail("no data rows");
  if (bad) return std::nullopt;
  return t;
}

std::optional<Curve> select_curve(const CsvTable& table, const CurveSelection& s, const std::string& field,
                                  FieldViolations& v) {
  const std::size_t before = v.list().size();
  auto find = [&](const std::string& name, const std::string& sub) {
    const int i = table.column(name);
    if (i < 0) v.add(field + sub, "no column \"" + name + "\" (columns: " + [&] {
      std::string all;
      for (const auto& c : table.columns) all += (all.empty() ? "" : ", ") + c;
      return all;
    }() + ")");
    return i;
  };
  int xi = -1, yi = -1;
  if (!s.x.empty()) {
    xi = find(s.x, ".x");
  } else {
    for (const char* n : {"t", "T", "time"})
      if ((xi = table.column(n)) >= 0) break;
    if (xi < 0) xi = 0;
  }
  yi = s.y.empty() ? static_cast<int>(table.columns.size()) - 1 : find(s.y, ".y");
  int wi = -1;
  double wv = 0;
  if (!s.where.empty()) {
    const auto eq = s.where.find('=');
    if (eq == std::string::npos) {
      v.add(field + ".where", "must be column=value, got \"" + s.where + "\"");
    } else {
      wi = find(s.where.substr(0, eq), ".where");
      if (!parse_number(trim(s.where.substr(eq + 1)), &wv))
        v.add(field + ".where", "value must be a finite number, got \"" + s.where.substr(eq + 1) + "\"");
    }
  }
  if (v.list().size() != before) return std::nullopt;
  Curve c;
  c.x_name = table.columns[xi];
  c.y_name = table.columns[yi];
  for (const auto& row : table.rows) {
    if (wi >= 0 && row[wi] != wv) continue;
    c.x.push_back(row[xi]);
    c.y.push_back(row[yi]);
  }
  if (c.x.empty()) {
    v.add(field + ".where", "no rows match " + s.where);
    return std::nullopt;
  }
  return c;
}

}  // namespace fsdyn::results
