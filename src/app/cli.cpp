#include "app/cli.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>

namespace app {
namespace {

constexpr std::size_t kNameColumn = 28;  // the option table's left column
constexpr std::size_t kLineWidth = 100;

std::string number_text(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", x);
  return text;
}

// `text` broken into lines of at most `width` characters at spaces
std::string wrapped(const std::string& text, std::size_t width) {
  std::string out, line;
  std::istringstream words(text);
  for (std::string word; words >> word;) {
    if (!line.empty() && line.size() + 1 + word.size() > width) out += line + "\n", line.clear();
    line += (line.empty() ? "" : " ") + word;
  }
  return out + line;
}

// The option table as `bucketdem COMMAND --help` prints it: the usage line first, the
// value's name beside the option, its range and default after the description.
class HelpFormatter : public CLI::Formatter {
 public:
  HelpFormatter() {
    label("Usage", "usage");
    label("OPTIONS", "options");
    column_width(kNameColumn);
  }

  std::string make_help(const CLI::App* app, std::string name, CLI::AppFormatMode mode) const override {
    std::string text = make_usage(app, name) + "\n" + make_description(app) + make_positionals(app) +
                       make_groups(app, mode) + "\n" + make_footer(app);
    // one blank line between the parts, however each part ends
    for (std::size_t at; (at = text.find("\n\n\n")) != std::string::npos;) text.erase(at, 1);
    return text;
  }

  std::string make_option_opts(const CLI::Option* opt) const override {
    const std::string value = metavar(opt);
    if (opt->get_type_size() == 0 || value.empty()) return "";
    return " " + value + (takes_many(opt) ? " ..." : "");
  }

  std::string make_option_desc(const CLI::Option* opt) const override {
    std::vector<std::string> notes;
    if (opt->get_required()) notes.push_back("required");
    if (const std::string range = constraints(opt); !range.empty()) notes.push_back(range);
    const std::string shown = opt->get_default_str();
    if (opt->get_type_size() != 0 && !shown.empty() && shown != "[]") notes.push_back("default " + shown);
    if (!opt->get_allow_extra_args() && opt->get_expected_max() > 1) notes.push_back("repeatable");
    std::string text = opt->get_description();
    for (std::size_t k = 0; k < notes.size(); ++k) text += (k ? "; " : " (") + notes[k];
    if (!notes.empty()) text += ")";
    return wrapped(text, kLineWidth - kNameColumn);
  }

 private:
  // CLI11 joins the value's name and the validators' descriptions with ':'
  static std::string metavar(const CLI::Option* opt) {
    const std::string type = opt->get_type_name();
    return type.substr(0, type.find(':'));
  }
  static std::string constraints(const CLI::Option* opt) {
    const std::string type = opt->get_type_name();
    const std::size_t colon = type.find(':');
    return colon == std::string::npos ? "" : type.substr(colon + 1);
  }
  static bool takes_many(const CLI::Option* opt) {
    return opt->get_allow_extra_args() && opt->get_expected_max() > 1;
  }
};

// the whole of text as a decimal number (no hex, no leading '+', no trailing characters)
template <class T>
bool parse_whole(const std::string& text, T& value) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  return !text.empty() && ec == std::errc() && ptr == end;
}

CLI::Validator number_check(const std::string& description, std::function<bool(double)> accepts) {
  return CLI::Validator(
      [description, accepts](std::string& text) -> std::string {
        double x = 0.0;
        if (parse_whole(text, x) && std::isfinite(x) && accepts(x)) return "";
        return "expects a number " + description + ", got '" + text + "'";
      },
      description);
}

}  // namespace

void set_up_command(CLI::App& app, const std::string& footer) {
  app.formatter(std::make_shared<HelpFormatter>());
  app.option_defaults()->always_capture_default();
  app.set_help_flag("-h,--help", "print this help and exit");
  app.footer(footer);
}

std::filesystem::path out_dir_or_default(const std::string& out, const std::string& command,
                                         const std::string& named_after) {
  if (!out.empty()) return out;
  return std::filesystem::path("output") / command / std::filesystem::path(named_after).stem();
}

bool parse_command_line(CLI::App& app, const Args& args) {
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them from the back
  try {
    app.parse(reversed);
  } catch (const CLI::CallForHelp&) {
    std::fputs(app.help().c_str(), stdout);
    return true;
  } catch (const CLI::RequiredError&) {
    // CLI11 checks the required options before the unknown ones: a misspelt option
    // would be reported as the option missing
    if (!app.remaining().empty()) throw CLI::ExtrasError(app.remaining());
    throw;
  } catch (const CLI::ArgumentMismatch&) {
    // CLI11 says "At Most 1 required but received 2"; the user wrote the option twice
    for (const CLI::Option* o : app.get_options())
      if (o->count() > 1 && o->get_expected_max() <= 1 && o->get_multi_option_policy() == CLI::MultiOptionPolicy::Throw)
        throw usage_error("option '" + o->get_name() + "' given twice");
    throw;
  }
  return false;
}

CLI::ValidationError usage_error(const std::string& what) { return CLI::ValidationError(what); }

CLI::Validator integer_in(long long lo, long long hi) {
  const std::string range = "in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        long long x = 0;
        if (parse_whole(text, x) && x >= lo && x <= hi) {
          text = std::to_string(x);  // CLI11 converts in base 0: "010" would be 8
          return "";
        }
        return "expects an integer " + range + ", got '" + text + "'";
      },
      range);
}

CLI::Validator number_in(double lo, double hi) {
  return number_check("in [" + number_text(lo) + ", " + number_text(hi) + "]",
                      [lo, hi](double x) { return x >= lo && x <= hi; });
}

CLI::Validator number_between(double lo, double hi) {
  return number_check("in (" + number_text(lo) + ", " + number_text(hi) + ")",
                      [lo, hi](double x) { return x > lo && x < hi; });
}

CLI::Validator positive_number() {
  return number_check("> 0", [](double x) { return x > 0.0; });
}

CLI::Validator non_negative_number() {
  return number_check(">= 0", [](double x) { return x >= 0.0; });
}

CLI::Validator non_empty(const std::string& what) {
  return CLI::Validator(
      [what](std::string& text) -> std::string { return text.empty() ? "needs " + what + ", got ''" : ""; }, "");
}

CLI::Option* add_flag(CLI::App& app, const std::string& name, bool& value, const std::string& description) {
  return app.add_flag(name, value, description)
      ->multi_option_policy(CLI::MultiOptionPolicy::Throw)
      ->disable_flag_override();
}

CLI::Option* add_text(CLI::App& app, const std::string& name, std::string& value, const std::string& metavar,
                      const std::string& description) {
  return app.add_option(name, value, description)->type_name(metavar)->check(non_empty("a non-empty " + metavar));
}

CLI::Option* add_path(CLI::App& app, const std::string& name, std::filesystem::path& value, const std::string& metavar,
                      const std::string& description) {
  return app.add_option(name, value, description)->type_name(metavar)->check(non_empty("a non-empty " + metavar));
}

CLI::Option* add_integer(CLI::App& app, const std::string& name, int& value, long long lo, long long hi,
                         const std::string& description) {
  return app.add_option(name, value, description)->type_name("N")->transform(integer_in(lo, hi));
}

CLI::Option* add_integer(CLI::App& app, const std::string& name, long long& value, long long lo, long long hi,
                         const std::string& description) {
  return app.add_option(name, value, description)->type_name("N")->transform(integer_in(lo, hi));
}

CLI::Option* add_number(CLI::App& app, const std::string& name, double& value, const CLI::Validator& range,
                        const std::string& metavar, const std::string& description) {
  return app.add_option(name, value, description)->type_name(metavar)->check(range);
}

CLI::Option* add_repeatable(CLI::App& app, const std::string& name, std::vector<std::string>& values,
                            const std::string& metavar, const std::string& description) {
  return app.add_option(name, values, description)->type_name(metavar)->allow_extra_args(false);
}

CLI::Option* add_list(CLI::App& app, const std::string& name, std::vector<std::string>& values,
                      const std::string& metavar, const std::string& description) {
  return app.add_option(name, values, description)->type_name(metavar);
}

}  // namespace app
