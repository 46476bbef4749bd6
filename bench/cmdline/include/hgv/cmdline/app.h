#pragma once
// The bench's command lines: CLI11 behind a plain interface (issue 9). CLI11 is header-only and
// the heaviest code of the build (8 CPU-s per translation unit that includes it, 13 with one
// App); src/app.cc is the only file that includes it, so every program pays it once, here. Each
// call does what the CLI11 call of the same name does (same help, messages and exit codes), and
// the interface has what the bench's programs use, nothing more: options of the value types
// below, flags, the checks of Check, required / needs / excludes / hidden groups, an option group
// that requires some of its options, subcommands and callbacks.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace CLI {
class App;
class Option;
class Validator;
}  // namespace CLI

namespace hgv::cmdline {

// A check of an option's value: CLI11's validators of the same names. A refused value ends the
// parse with CLI11's message (e.g. "--rate: Value must be a positive number") and exit code 105.
class Check {
 public:
  static Check ExistingFile();
  static Check PositiveNumber();
  static Check NonNegativeNumber();
  // Inclusive; the type of the bounds is the type named in the help and in the refusal.
  static Check Range(int min, int max);
  static Check Range(std::uint64_t min, std::uint64_t max);
  static Check Range(double min, double max);
  static Check IsMember(std::vector<std::string> values);

 private:
  explicit Check(std::shared_ptr<const CLI::Validator> validator);
  std::shared_ptr<const CLI::Validator> validator_;
  friend class Option;
};

// One option of a command line (a handle: copies name the same option).
class Option {
 public:
  Option& Required();
  Option& Check(const cmdline::Check& check);
  // The help section it is listed under; "" hides it from --help (internal options).
  Option& Group(const std::string& name);
  // This option is refused without `other` / together with `other` (both ways).
  Option& Needs(const Option& other);
  Option& Excludes(const Option& other);

 private:
  explicit Option(CLI::Option* option) : option_(option) {}
  CLI::Option* option_;
  friend class Options;
};

// The options of a command, a subcommand or an option group. A name is CLI11's: "-c,--config",
// "--plan", or a positional "config"; a flag "!--no-plots" sets its bool to false.
class Options {
 public:
  Option AddOption(const std::string& name, std::string& value, const std::string& description);
  Option AddOption(const std::string& name, int& value, const std::string& description);
  Option AddOption(const std::string& name, std::int64_t& value, const std::string& description);
  Option AddOption(const std::string& name, std::uint16_t& value, const std::string& description);
  Option AddOption(const std::string& name, std::uint32_t& value, const std::string& description);
  Option AddOption(const std::string& name, std::uint64_t& value, const std::string& description);
  Option AddOption(const std::string& name, double& value, const std::string& description);
  // Repeatable, or a positional taking every remaining argument.
  Option AddOption(const std::string& name, std::vector<std::string>& values,
                   const std::string& description);
  Option AddOption(const std::string& name, std::vector<int>& values,
                   const std::string& description);
  Option AddFlag(const std::string& name, bool& value, const std::string& description);

 protected:
  explicit Options(CLI::App* app) : app_(app) {}
  CLI::App* app_;
};

// Options of which a given number must be given (CLI11's option group).
class OptionGroup : public Options {
 public:
  OptionGroup& RequireOption(int count);  // exactly `count` of them

 private:
  using Options::Options;
  friend class Command;
};

// The thrown error a callback raises for a missing option: "<what> is required", exit code 106.
class RequiredError : public std::runtime_error {
 public:
  explicit RequiredError(const std::string& what)
      : std::runtime_error(what + " is required"), what_(what) {}
  const std::string& missing() const { return what_; }

 private:
  std::string what_;
};

// A value refused after the parse, where the program reads it: what() is "<option>: <why>".
class ValidationError : public std::runtime_error {
 public:
  ValidationError(const std::string& option, const std::string& why)
      : std::runtime_error(option + ": " + why) {}
};

// A program's command line or one of its subcommands.
class Command : public Options {
 public:
  OptionGroup AddOptionGroup(const std::string& name, const std::string& description);
  Command AddSubcommand(const std::string& name, const std::string& description);
  Command& RequireSubcommand(int count);  // exactly `count`
  // Runs after a successful parse of this command (of a subcommand: when it was given). A
  // RequiredError it throws fails the parse like a missing required option.
  Command& Callback(std::function<void()> callback);

 protected:
  using Options::Options;
};

class App : public Command {
 public:
  explicit App(const std::string& description);
  ~App();
  App(const App&) = delete;
  App& operator=(const App&) = delete;

  // Parses the command line. std::nullopt: go on; otherwise the program ends with this exit code
  // (CLI11_PARSE's: --help printed, 0; an error printed to stderr with its CLI11 code).
  std::optional<int> Parse(int argc, const char* const* argv);

 private:
  explicit App(std::unique_ptr<CLI::App> app);
  std::unique_ptr<CLI::App> owned_;
};

}  // namespace hgv::cmdline
