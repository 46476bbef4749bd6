// The one translation unit of the build that includes CLI11 (hgv/cmdline/app.h).
#include "hgv/cmdline/app.h"

#include <CLI/CLI.hpp>

namespace hgv::cmdline {

// CLI11 takes validators by value (Option::check), so a CLI::Validator copy of a validator object
// checks, describes and refuses exactly as the object does.
Check::Check(std::shared_ptr<const CLI::Validator> validator) : validator_(std::move(validator)) {}

Check Check::ExistingFile() {
  return Check(std::make_shared<const CLI::Validator>(CLI::ExistingFile));
}
Check Check::PositiveNumber() {
  return Check(std::make_shared<const CLI::Validator>(CLI::PositiveNumber));
}
Check Check::NonNegativeNumber() {
  return Check(std::make_shared<const CLI::Validator>(CLI::NonNegativeNumber));
}
Check Check::Range(int min, int max) {
  return Check(std::make_shared<const CLI::Validator>(CLI::Range(min, max)));
}
Check Check::Range(std::uint64_t min, std::uint64_t max) {
  return Check(std::make_shared<const CLI::Validator>(CLI::Range(min, max)));
}
Check Check::Range(double min, double max) {
  return Check(std::make_shared<const CLI::Validator>(CLI::Range(min, max)));
}
Check Check::IsMember(std::vector<std::string> values) {
  return Check(std::make_shared<const CLI::Validator>(CLI::IsMember(std::move(values))));
}

Option& Option::Required() {
  option_->required();
  return *this;
}
Option& Option::Check(const cmdline::Check& check) {
  option_->check(*check.validator_);
  return *this;
}
Option& Option::Group(const std::string& name) {
  option_->group(name);
  return *this;
}
Option& Option::Needs(const Option& other) {
  option_->needs(other.option_);
  return *this;
}
Option& Option::Excludes(const Option& other) {
  option_->excludes(other.option_);
  return *this;
}

Option Options::AddOption(const std::string& name, std::string& value,
                          const std::string& description) {
  return Option(app_->add_option(name, value, description));
}
Option Options::AddOption(const std::string& name, int& value, const std::string& description) {
  return Option(app_->add_option(name, value, description));
}
Option Options::AddOption(const std::string& name, std::int64_t& value,
                          const std::string& description) {
  return Option(app_->add_option(name, value, description));
}
Option Options::AddOption(const std::string& name, std::uint16_t& value,
                          const std::string& description) {
  return Option(app_->add_option(name, value, description));
}
Option Options::AddOption(const std::string& name, std::uint32_t& value,
                          const std::string& description) {
  return Option(app_->add_option(name, value, description));
}
Option Options::AddOption(const std::string& name, std::uint64_t& value,
                          const std::string& description) {
  return Option(app_->add_option(name, value, description));
}
Option Options::AddOption(const std::string& name, double& value, const std::string& description) {
  return Option(app_->add_option(name, value, description));
}
Option Options::AddOption(const std::string& name, std::vector<std::string>& values,
                          const std::string& description) {
  return Option(app_->add_option(name, values, description));
}
Option Options::AddOption(const std::string& name, std::vector<int>& values,
                          const std::string& description) {
  return Option(app_->add_option(name, values, description));
}
Option Options::AddFlag(const std::string& name, bool& value, const std::string& description) {
  return Option(app_->add_flag(name, value, description));
}

OptionGroup& OptionGroup::RequireOption(int count) {
  app_->require_option(count);
  return *this;
}

OptionGroup Command::AddOptionGroup(const std::string& name, const std::string& description) {
  return OptionGroup(app_->add_option_group(name, description));
}
Command Command::AddSubcommand(const std::string& name, const std::string& description) {
  return Command(app_->add_subcommand(name, description));
}
Command& Command::RequireSubcommand(int count) {
  app_->require_subcommand(count);
  return *this;
}
Command& Command::Callback(std::function<void()> callback) {
  app_->callback([callback = std::move(callback)] {
    try {
      callback();
    } catch (const RequiredError& e) {
      throw CLI::RequiredError(e.missing());
    }
  });
  return *this;
}

App::App(const std::string& description) : App(std::make_unique<CLI::App>(description)) {}
App::App(std::unique_ptr<CLI::App> app) : Command(app.get()), owned_(std::move(app)) {}
App::~App() = default;

std::optional<int> App::Parse(int argc, const char* const* argv) {
  try {
    owned_->parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return owned_->exit(e);
  }
  return std::nullopt;
}

}  // namespace hgv::cmdline
