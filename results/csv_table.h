// Reference data from CSV files: measured or published curves such as
// tests/validation/data/martin_moyce_1952_surge_front.csv. Lines starting with '#' are comments, the first
// other line names the columns, every further non-empty line holds one number per column.
//
// Invariants: every row of a parsed table has columns.size() finite numbers.
// Thread safety: pure functions.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "solvers/common/field_violations.h"

namespace fsdyn::results {

struct CsvTable {
  std::vector<std::string> comments;  // without the leading '#'
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  // Index of a column by name, or -1.
  int column(const std::string& name) const;
};

// Parses `text`; problems go to `v` as "<field>: line N: ..." (field names the file option, e.g.
// "--reference"), all of them. Returns nullopt when any was found.
std::optional<CsvTable> parse_csv(const std::string& text, const std::string& field, FieldViolations& v);

// Which curve of a table to use: x and y columns (empty: x is the first of "t", "T", "time" present, else
// column 0; y is the last column), and an optional "column=value" row filter (e.g. "series_a_in=2.25").
struct CurveSelection {
  std::string x, y, where;
};

struct Curve {
  std::string x_name, y_name;
  std::vector<double> x, y;  // in file order
};

// The selected curve; violations (unknown column, bad filter, no rows left) are named by `field` + ".x",
// ".y", ".where" (e.g. "--ref-x").
std::optional<Curve> select_curve(const CsvTable& table, const CurveSelection& s, const std::string& field,
                                  FieldViolations& v);

}  // namespace fsdyn::results
