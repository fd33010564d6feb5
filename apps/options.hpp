#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "apps/exit_code.hpp"

namespace lockstep::apps {

/// One declared option of a command: a flag (`--json`) or an option with a value
/// (`--out DIR` or `--out=DIR`).
struct Option {
  std::string name;  ///< with its dashes: "--out"
  bool takesValue = false;
  /// Applies the option: a flag gets an empty string, an option with a value its value (never
  /// empty). Returns the error message for a value it does not accept, else an empty string.
  std::function<std::string(const std::string& value)> apply;
};

/// A flag that runs `set`.
Option flagOption(std::string name, std::function<void()> set);
/// A flag that sets `target` to true.
Option flagOption(std::string name, bool& target);
/// An option whose value `check` validates and applies (returns an error message or "").
Option valueOption(std::string name, std::function<std::string(const std::string&)> check);
/// An option taking any text (a name, a file, a folder) into `target` (a std::string, a path or
/// an optional path), which must outlive the parse.
template <class Target>
Option textOption(std::string name, Target& target) {
  return valueOption(std::move(name), [&target](const std::string& v) {
    target = v;
    return std::string();
  });
}

/// Whether an option's error message quotes the value it rejects.
enum class QuoteValue { No, Yes };

/// An option taking a decimal integer in [lo, hi], given to `set`. Any other value fails with
/// "NAME needs WHAT", followed by ", not 'VALUE'" with QuoteValue::Yes.
Option integerOption(std::string name, long long lo, long long hi, std::string what,
                     QuoteValue quote, std::function<void(long long)> set);
/// An option taking a decimal number >= `min`, given to `set`; otherwise it fails with
/// "NAME needs WHAT, not 'VALUE'".
Option numberOption(std::string name, double min, std::string what,
                    std::function<void(double)> set);

/// The command line of one command: its help text, its options and what it does with the
/// arguments that are not options. The same rules for every command: `-h`/`--help` prints the
/// help; an argument starting with '-' must be a declared option ("unknown option '...'", with
/// "; did you mean --NAME?" when a declared option is close, see core::NameSuggestion); an
/// option with a value takes the next argument or the text after '=' ("option --out needs a
/// value" when there is none or it is empty); a flag takes no value.
class OptionParser {
 public:
  /// `positional` gets each argument that is not an option, in order, and returns an error
  /// message or ""; without it, such an argument is an error.
  OptionParser(std::string help, std::vector<Option> options,
               std::function<std::string(const std::string&)> positional = nullptr);

  /// Parses `args` in order, applying each option as it comes. Returns nothing when the command
  /// should go on, or the exit code to stop with: Success once the help is printed (stdout),
  /// BadInput once the first error is printed (stderr, see usageError).
  [[nodiscard]] std::optional<ExitCode> parse(const std::vector<std::string>& args) const;

  [[nodiscard]] const std::string& help() const { return help_; }

 private:
  [[nodiscard]] const Option* find(std::string_view name) const;
  /// "unknown option 'ARG'", with the closest declared option when one is close.
  [[nodiscard]] std::string unknownOption(const std::string& arg, std::string_view name) const;

  std::string help_;
  std::vector<Option> options_;
  std::function<std::string(const std::string&)> positional_;
};

/// The whole of `s` as a decimal integer, or nullopt.
std::optional<long long> parseInt(std::string_view s);

/// Prints "lockstep: error: MSG" and, on a second line, where the command's help is (see
/// helpHint) to stderr; returns BadInput. `help` is the command's help text.
ExitCode usageError(const std::string& msg, std::string_view help);

/// "see 'lockstep help CMD' for its usage and options" for the help text of CMD (its first line
/// is "usage: lockstep CMD ..."), "see 'lockstep --help' for the commands" for the main help.
std::string helpHint(std::string_view help);

/// Prints "lockstep: error: MSG" to stderr; returns BadInput.
ExitCode inputError(const std::string& msg);

/// ": REASON", the system's words for errno (": Permission denied"), or "" when errno is 0.
/// Set errno to 0 before the call that may fail.
std::string systemReason();

}  // namespace lockstep::apps
