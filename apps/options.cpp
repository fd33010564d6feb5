#include "apps/options.hpp"

#include <cerrno>
#include <charconv>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <utility>

#include "core/base/suggest.hpp"

namespace lockstep::apps {

namespace {

// The command a help text belongs to ("usage: lockstep plan ..." gives "plan"), empty for the
// main help.
std::string_view commandOf(std::string_view help) {
  constexpr std::string_view prefix = "usage: lockstep ";
  if (!help.starts_with(prefix)) return {};
  const std::string_view rest = help.substr(prefix.size());
  const std::string_view word = rest.substr(0, rest.find_first_of(" \n"));
  return word.starts_with('<') ? std::string_view() : word;
}

}  // namespace

Option flagOption(std::string name, std::function<void()> set) {
  return {std::move(name), false, [set = std::move(set)](const std::string&) {
            set();
            return std::string();
          }};
}

Option flagOption(std::string name, bool& target) {
  return flagOption(std::move(name), [&target] { target = true; });
}

Option valueOption(std::string name, std::function<std::string(const std::string&)> check) {
  return {std::move(name), true, std::move(check)};
}

Option integerOption(std::string name, long long lo, long long hi, std::string what,
                     QuoteValue quote, std::function<void(long long)> set) {
  std::string needs = name + " needs " + what;
  return valueOption(std::move(name), [=, set = std::move(set)](const std::string& v) {
    const auto n = parseInt(v);
    if (!n || *n < lo || *n > hi)
      return quote == QuoteValue::Yes ? needs + ", not '" + v + "'" : needs;
    set(*n);
    return std::string();
  });
}

Option numberOption(std::string name, double min, std::string what,
                    std::function<void(double)> set) {
  std::string needs = name + " needs " + what;
  return valueOption(std::move(name), [=, set = std::move(set)](const std::string& v) {
    char* end = nullptr;
    const double x = std::strtod(v.c_str(), &end);
    if (end == v.c_str() || *end != '\0' || !(x >= min)) return needs + ", not '" + v + "'";
    set(x);
    return std::string();
  });
}

OptionParser::OptionParser(std::string help, std::vector<Option> options,
                           std::function<std::string(const std::string&)> positional)
    : help_(std::move(help)), options_(std::move(options)), positional_(std::move(positional)) {}

const Option* OptionParser::find(std::string_view name) const {
  for (const Option& o : options_)
    if (o.name == name) return &o;
  return nullptr;
}

std::string OptionParser::unknownOption(const std::string& arg, std::string_view name) const {
  core::NameSuggestion suggestion(name);
  for (const Option& o : options_) suggestion.consider(o.name);
  suggestion.consider("--help");
  std::string msg = "unknown option '" + arg + "'";
  if (suggestion.best()) msg += "; did you mean " + *suggestion.best() + "?";
  return msg;
}

std::optional<ExitCode> OptionParser::parse(const std::vector<std::string>& args) const {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "-h" || a == "--help") {
      std::cout << help_;
      return ExitCode::Success;
    }
    if (a.empty() || a[0] != '-') {
      const std::string error = positional_ ? positional_(a) : "unexpected argument '" + a + "'";
      if (!error.empty()) return usageError(error, help_);
      continue;
    }
    // "--name=value" gives an option its value in the same argument.
    const std::size_t eq = a.starts_with("--") ? a.find('=') : std::string::npos;
    const std::string name = a.substr(0, eq);
    const Option* option = find(name);
    if (!option) return usageError(unknownOption(a, name), help_);
    std::string value;
    if (!option->takesValue) {
      if (eq != std::string::npos) return usageError("option " + name + " takes no value", help_);
    } else if (eq != std::string::npos) {
      value = a.substr(eq + 1);
    } else if (i + 1 < args.size()) {
      value = args[++i];
    }
    if (option->takesValue && value.empty())
      return usageError("option " + name + " needs a value", help_);
    if (const std::string error = option->apply(value); !error.empty())
      return usageError(error, help_);
  }
  return std::nullopt;
}

std::optional<long long> parseInt(std::string_view s) {
  long long v = 0;
  auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size()) return std::nullopt;
  return v;
}

ExitCode usageError(const std::string& msg, std::string_view help) {
  std::cerr << "lockstep: error: " << msg << "\n" << helpHint(help) << "\n";
  return ExitCode::BadInput;
}

std::string helpHint(std::string_view help) {
  const std::string_view command = commandOf(help);
  if (command.empty()) return "see 'lockstep --help' for the commands";
  return "see 'lockstep help " + std::string(command) + "' for its usage and options";
}

std::string systemReason() {
  return errno != 0 ? std::string(": ") + std::strerror(errno) : std::string();
}

ExitCode inputError(const std::string& msg) {
  std::cerr << "lockstep: error: " << msg << "\n";
  return ExitCode::BadInput;
}

}  // namespace lockstep::apps
