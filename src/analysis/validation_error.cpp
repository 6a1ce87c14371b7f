#include "analysis/validation_error.h"

#include <algorithm>
#include <sstream>

namespace analysis {

namespace {

// the message lists this many issues and then counts the rest: a file with a
// bad column would otherwise produce one line per row
constexpr std::size_t kIssuesInMessage = 20;

std::string summarize(const std::vector<ValidationIssue>& issues) {
  std::ostringstream out;
  std::size_t errors = 0;
  for (const ValidationIssue& issue : issues)
    if (issue.severity == ValidationIssue::Severity::error) ++errors;
  out << "invalid measured data (" << errors << (errors == 1 ? " error" : " errors") << ")";
  std::size_t shown = 0;
  for (const ValidationIssue& issue : issues) {
    if (shown == kIssuesInMessage) {
      out << "\n  ... and " << (issues.size() - shown) << " more";
      break;
    }
    out << "\n  " << issue.to_string();
    ++shown;
  }
  return out.str();
}

}  // namespace

std::string ValidationIssue::to_string() const {
  std::ostringstream out;
  out << file;
  if (row > 0) out << " row " << row;
  if (column > 0) out << (row > 0 ? ", " : " ") << "column " << column << " (" << column_name << ")";
  else if (!column_name.empty()) out << (row > 0 ? ", " : " ") << "column " << column_name;
  out << ": ";
  if (severity == Severity::warning) out << "warning: ";
  out << message;
  return out.str();
}

ValidationError::ValidationError(std::vector<ValidationIssue> issues)
    : std::runtime_error(summarize(issues)), issues_(std::move(issues)) {}

void IssueList::error(std::size_t row, std::size_t column, std::string column_name, std::string message) {
  issues_.push_back({file_, row, column, std::move(column_name), std::move(message),
                     ValidationIssue::Severity::error});
}

void IssueList::warning(std::size_t row, std::size_t column, std::string column_name, std::string message) {
  issues_.push_back({file_, row, column, std::move(column_name), std::move(message),
                     ValidationIssue::Severity::warning});
}

bool IssueList::has_errors() const {
  return std::any_of(issues_.begin(), issues_.end(), [](const ValidationIssue& issue) {
    return issue.severity == ValidationIssue::Severity::error;
  });
}

std::vector<ValidationIssue> IssueList::warnings() const {
  std::vector<ValidationIssue> out;
  for (const ValidationIssue& issue : issues_)
    if (issue.severity == ValidationIssue::Severity::warning) out.push_back(issue);
  return out;
}

void IssueList::throw_if_errors() const {
  if (has_errors()) throw ValidationError(issues_);
}

}  // namespace analysis
