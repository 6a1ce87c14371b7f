// The command line of every subcommand, parsed by CLI11 (https://github.com/CLIUtils/CLI11):
// the help is generated from the declared options (type, range, default), and every
// command shares the same strictness: an unknown option, a missing or malformed value
// and a single-valued option given twice are errors (exit 2), reported on the first
// stderr line as "bucketdem COMMAND: message", the option named.
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <string>
#include <vector>

#include "app/commands.h"

namespace app {

// A command's parser, "bucketdem COMMAND": the description comes before the option table,
// the footer (e.g. the exit codes) after it; every option's default is shown.
void set_up_command(CLI::App& app, const std::string& footer);

// Parses the arguments after the command's name into the options of `app`. True when
// --help was asked (the help printed on stdout, the command does nothing else). A bad
// command line throws CLI::ParseError; report_current_exception (exit_codes.h) prints it
// and returns exit 2. A command's own checks throw usage_error for the same treatment.
bool parse_command_line(CLI::App& app, const Args& args);

// The folder a command writes to: `out` when given, else output/COMMAND/NAME, NAME the stem of
// the file the command is about (output/diagnose/rig for --measured rig.csv)
std::filesystem::path out_dir_or_default(const std::string& out, const std::string& command,
                                         const std::string& named_after);

// "bucketdem COMMAND: what", exit 2, for a check CLI11 cannot express (options that
// exclude each other, a list that must match another)
CLI::ValidationError usage_error(const std::string& what);

// Value checks with the project's wording ("--threads: expects an integer in [0, 1024],
// got '1e3'"). CLI::Range is not used for these: it converts with strtoll in base 0
// (010 is 8, 0x10 is 16), lets NaN through and prints doubles with six decimals.
// integer_in rewrites the value in plain decimal: add it with ->transform, not ->check
// (a check sees a copy), so that CLI11's own conversion reads 010 as 10.
CLI::Validator integer_in(long long lo, long long hi);
CLI::Validator number_in(double lo, double hi);       // finite, lo <= x <= hi
CLI::Validator number_between(double lo, double hi);  // finite, lo < x < hi
CLI::Validator positive_number();                     // finite, x > 0
CLI::Validator non_negative_number();                 // finite, x >= 0
CLI::Validator non_empty(const std::string& what = "a value");

// The kinds of option the commands take. Each returns the option for further settings
// (->group, ->check, ->required). `metavar` names the value in the help (N, DIR, FILE).
CLI::Option* add_flag(CLI::App& app, const std::string& name, bool& value, const std::string& description);
CLI::Option* add_text(CLI::App& app, const std::string& name, std::string& value, const std::string& metavar,
                      const std::string& description);  // a non-empty value when given
CLI::Option* add_path(CLI::App& app, const std::string& name, std::filesystem::path& value, const std::string& metavar,
                      const std::string& description);  // a non-empty path when given
CLI::Option* add_integer(CLI::App& app, const std::string& name, int& value, long long lo, long long hi,
                         const std::string& description);
CLI::Option* add_integer(CLI::App& app, const std::string& name, long long& value, long long lo, long long hi,
                         const std::string& description);
CLI::Option* add_number(CLI::App& app, const std::string& name, double& value, const CLI::Validator& range,
                        const std::string& metavar, const std::string& description);
// given many times, one value each: --set a=1 --set b=2
CLI::Option* add_repeatable(CLI::App& app, const std::string& name, std::vector<std::string>& values,
                            const std::string& metavar, const std::string& description);
// one option, many values: --runs A B C
CLI::Option* add_list(CLI::App& app, const std::string& name, std::vector<std::string>& values,
                      const std::string& metavar, const std::string& description);

}  // namespace app
