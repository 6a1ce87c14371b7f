// Problems found in measured data, phrased for the person who has to fix the file.
//
// Rows are numbered as a spreadsheet numbers them: row 1 is the CSV header, row 2
// the first sample (so "row 13" is line 13 of the file). Columns are 1-based and
// also named. A whole-file or whole-column problem has row 0 / column 0.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace analysis {

struct ValidationIssue {
  enum class Severity { error, warning };

  std::string file;         // as given by the caller (path or label)
  std::size_t row = 0;      // 0: not tied to one row
  std::size_t column = 0;   // 1-based; 0: not tied to one column
  std::string column_name;  // header text of the column, if any
  std::string message;
  Severity severity = Severity::error;

  // "M.csv row 13, column 3 (fz_N): empty cell"
  std::string to_string() const;
  // the same without the file: "row 13, column 3 (fz_N): empty cell"
  std::string place_and_message() const;
};

// Thrown when measured data (CSV or metadata) cannot be used; carries every
// error found, not just the first, so one round of fixing is enough.
class ValidationError : public std::runtime_error {
 public:
  // unlisted: issues found beyond those given (counted, not stored)
  explicit ValidationError(std::vector<ValidationIssue> issues, std::size_t unlisted = 0);
  const std::vector<ValidationIssue>& issues() const { return issues_; }

 private:
  std::vector<ValidationIssue> issues_;
};

// Collects issues while a file is checked; throws at the end if any is an error. The
// first kMaxStoredIssues are kept (warnings half of them at most), the rest only
// counted: a file of millions of bad cells must not need gigabytes to be refused.
class IssueList {
 public:
  explicit IssueList(std::string file) : file_(std::move(file)) {}

  void error(std::size_t row, std::size_t column, std::string column_name, std::string message);
  void warning(std::size_t row, std::size_t column, std::string column_name, std::string message);
  bool has_errors() const;
  const std::vector<ValidationIssue>& issues() const { return issues_; }
  std::vector<ValidationIssue> warnings() const;
  const std::string& file() const { return file_; }
  // throws ValidationError with all issues if there is at least one error
  void throw_if_errors() const;

  static constexpr std::size_t kMaxStoredIssues = 1000;

 private:
  void add(ValidationIssue issue);

  std::string file_;
  std::vector<ValidationIssue> issues_;
  std::size_t unstored_ = 0;
  bool has_errors_ = false;
};

}  // namespace analysis
