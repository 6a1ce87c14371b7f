#include "analysis/validation_error.h"

#include <algorithm>
#include <sstream>

namespace analysis {

namespace {

// the message lists this many issues and then counts the rest: a file with a
// bad column would otherwise produce one line per row
constexpr std::size_t kIssuesInMessage = 20;

std::string summarize(const std::vector<ValidationIssue>& issues, std::size_t unlisted) {
  std::ostringstream out;
  std::size_t errors = 0;
  for (const ValidationIssue& issue : issues)
    if (issue.severity == ValidationIssue::Severity::error) ++errors;
  // the first line names the file: it is the line a command's caller sees first
  if (!issues.empty() && !issues.front().file.empty()) out << issues.front().file << ": ";
  out << "invalid data (" << errors << (errors == 1 ? " error" : " errors") << ")";
  // and the first error's place and reason, so that the first line alone says what to fix
  const auto first = std::find_if(issues.begin(), issues.end(),
                                  [](const ValidationIssue& i) { return i.severity == ValidationIssue::Severity::error; });
  if (first != issues.end()) out << ": " << first->place_and_message();
  std::size_t shown = 0;
  for (const ValidationIssue& issue : issues) {
    if (shown == kIssuesInMessage) break;
    out << "\n  " << issue.to_string();
    ++shown;
  }
  if (issues.size() + unlisted > shown) out << "\n  ... and " << (issues.size() + unlisted - shown) << " more";
  return out.str();
}

}  // namespace

std::string ValidationIssue::to_string() const {
  return file + (row > 0 || column > 0 || !column_name.empty() ? " " : ": ") + place_and_message();
}

std::string ValidationIssue::place_and_message() const {
  std::ostringstream out;
  if (row > 0) out << "row " << row;
  if (column > 0) out << (row > 0 ? ", " : "") << "column " << column << " (" << column_name << ")";
  else if (!column_name.empty()) out << (row > 0 ? ", " : "") << "column " << column_name;
  if (row > 0 || column > 0 || !column_name.empty()) out << ": ";
  if (severity == Severity::warning) out << "warning: ";
  out << message;
  return out.str();
}

ValidationError::ValidationError(std::vector<ValidationIssue> issues, std::size_t unlisted)
    : std::runtime_error(summarize(issues, unlisted)), issues_(std::move(issues)) {}

void IssueList::add(ValidationIssue issue) {
  const bool error = issue.severity == ValidationIssue::Severity::error;
  has_errors_ = has_errors_ || error;
  // warnings fill half the list at most, so that the errors that follow them are kept
  if (issues_.size() < (error ? kMaxStoredIssues : kMaxStoredIssues / 2)) {
    issues_.push_back(std::move(issue));
  } else {
    ++unstored_;
  }
}

void IssueList::error(std::size_t row, std::size_t column, std::string column_name, std::string message) {
  add({file_, row, column, std::move(column_name), std::move(message), ValidationIssue::Severity::error});
}

void IssueList::warning(std::size_t row, std::size_t column, std::string column_name, std::string message) {
  add({file_, row, column, std::move(column_name), std::move(message), ValidationIssue::Severity::warning});
}

bool IssueList::has_errors() const { return has_errors_; }

std::vector<ValidationIssue> IssueList::warnings() const {
  std::vector<ValidationIssue> out;
  for (const ValidationIssue& issue : issues_)
    if (issue.severity == ValidationIssue::Severity::warning) out.push_back(issue);
  return out;
}

void IssueList::throw_if_errors() const {
  if (has_errors()) throw ValidationError(issues_, unstored_);
}

}  // namespace analysis
