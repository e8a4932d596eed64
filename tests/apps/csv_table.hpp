#pragma once

// A CSV file the CLI writes (a header line, then rows; a field may be "quoted"), read by
// column name: trials.csv of `icosa policy trials`, muscles.csv of `icosa policy analyze`.

#include <gtest/gtest.h>

#include <array>
#include <cstddef>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace icosa::cli_testing {

class CsvRow {
 public:
  using Columns = std::map<std::string, std::size_t>;
  CsvRow(std::shared_ptr<const Columns> columns, std::vector<std::string> fields)
      : columns_(std::move(columns)), fields_(std::move(fields)) {}
  const std::string& text(const std::string& column) const {
    const auto at = columns_->find(column);
    if (at == columns_->end() || at->second >= fields_.size()) {
      throw std::out_of_range("no column '" + column + "'");
    }
    return fields_[at->second];
  }
  double number(const std::string& column) const { return std::stod(text(column)); }

 private:
  std::shared_ptr<const Columns> columns_;
  std::vector<std::string> fields_;
};

class CsvTable {
 public:
  explicit CsvTable(const std::string& csv) {
    std::istringstream in(csv);
    std::string line;
    std::getline(in, line);
    const auto header = fields_of(line);
    auto columns = std::make_shared<CsvRow::Columns>();
    for (std::size_t i = 0; i < header.size(); ++i) (*columns)[header[i]] = i;
    columns_ = columns;
    while (std::getline(in, line)) {
      if (!line.empty()) rows_.emplace_back(columns_, fields_of(line));
    }
  }

  const std::vector<CsvRow>& rows() const { return rows_; }
  // The rows whose `group` column is `group`, in file order.
  std::vector<CsvRow> group(const std::string& group) const {
    std::vector<CsvRow> out;
    for (const auto& row : rows_) {
      if (row.text("group") == group) out.push_back(row);
    }
    return out;
  }
  // The one row of `group` named `name` (fails the test when there is none).
  CsvRow row(const std::string& group, const std::string& name) const {
    for (const auto& r : rows_) {
      if (r.text("group") == group && r.text("name") == name) return r;
    }
    ADD_FAILURE() << "no trial '" << name << "' in group '" << group << "'";
    return CsvRow(columns_, std::vector<std::string>(columns_->size(), "nan"));
  }

 private:
  static std::vector<std::string> fields_of(const std::string& line) {
    std::vector<std::string> fields(1);
    bool quoted = false;
    for (const char c : line) {
      if (c == '"') {
        quoted = !quoted;
      } else if (c == ',' && !quoted) {
        fields.emplace_back();
      } else {
        fields.back().push_back(c);
      }
    }
    return fields;
  }
  std::shared_ptr<const CsvRow::Columns> columns_;
  std::vector<CsvRow> rows_;
};

// "one" ... "twelve" (capitalised when `capital`), as the doc writes small counts.
inline std::string count_word(int n, bool capital = false) {
  static const std::array<const char*, 13> words{"no",   "one",    "two",   "three", "four",
                                                 "five", "six",    "seven", "eight", "nine",
                                                 "ten",  "eleven", "twelve"};
  std::string word = n >= 0 && n <= 12 ? words[static_cast<std::size_t>(n)] : std::to_string(n);
  if (capital && !word.empty() && word[0] >= 'a' && word[0] <= 'z') word[0] -= 'a' - 'A';
  return word;
}

}  // namespace icosa::cli_testing
