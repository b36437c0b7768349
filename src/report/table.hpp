// report/table.hpp — fixed-format tables described once: header, units and rows come from one spec.
#pragma once

#include <initializer_list>
#include <string>
#include <vector>

namespace seastrip::report {

struct Column {
  std::string title;  ///< column header
  std::string unit;   ///< printed on the units row, in brackets; "-" for dimensionless
  int width = 10;     ///< field width
  int precision = 4;  ///< digits after the point (F) or of the mantissa (E)
  char type = 'F';    ///< 'F' fixed, 'E' exponent, 'I' integer, 'S' text
};

class Table {
 public:
  explicit Table(std::vector<Column> columns) : columns_(std::move(columns)) {}
  [[nodiscard]] std::string header() const;  ///< title row, units row and a rule
  /// One row: numbers for F/E/I columns, text for S columns, in order.
  struct Cell {
    double number = 0.0;
    std::string text;
    Cell(double v) : number(v) {}                    // NOLINT(google-explicit-constructor)
    Cell(int v) : number(v) {}                       // NOLINT(google-explicit-constructor)
    Cell(std::size_t v) : number(static_cast<double>(v)) {}  // NOLINT
    Cell(std::string s) : text(std::move(s)) {}      // NOLINT(google-explicit-constructor)
    Cell(const char* s) : text(s) {}                 // NOLINT(google-explicit-constructor)
  };
  [[nodiscard]] std::string row(std::initializer_list<Cell> cells) const;
  [[nodiscard]] std::string rule() const;

 private:
  std::vector<Column> columns_;
};

/// Format a number for a fixed-format report; a non-finite value is an internal error (throws).
std::string fixed(double v, int width, int precision);
std::string expo(double v, int width, int precision);

}  // namespace seastrip::report
