#pragma once
// Reading the CSV files WalkLab writes and reads (run logs, survival tables).
#include <sstream>
#include <string>
#include <vector>

namespace walklab::analysis {

/// The comma-separated cells of one line, each trimmed of spaces and a trailing carriage return.
inline std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) {
    while (!cell.empty() && (cell.back() == '\r' || cell.back() == ' ')) cell.pop_back();
    while (!cell.empty() && cell.front() == ' ') cell.erase(cell.begin());
    cells.push_back(cell);
  }
  return cells;
}

}  // namespace walklab::analysis
