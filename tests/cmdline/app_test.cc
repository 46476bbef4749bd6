// hgv::cmdline (bench/cmdline): what each call of the wrapper does to a parse, through CLI11:
// values of every option kind, each check's refusal and message, required / needs / excludes,
// option groups, subcommands and callbacks, --help, and the exit codes of each.
#include "hgv/cmdline/app.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

namespace hgv::cmdline {
namespace app_test {

// One parse of `args` (after the program name), with what it printed.
struct Outcome {
  std::optional<int> exit;
  std::string out, err;
};

Outcome Parse(App& app, std::vector<std::string> args) {
  args.insert(args.begin(), "prog");
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  Outcome o;
  o.exit = app.Parse(static_cast<int>(argv.size()), argv.data());
  o.out = testing::internal::GetCapturedStdout();
  o.err = testing::internal::GetCapturedStderr();
  return o;
}

// CLI11's exit codes (CLI::ExitCodes) the programs' callers see.
constexpr int kValidationError = 105;
constexpr int kRequiredError = 106;
constexpr int kRequiresError = 107;
constexpr int kExcludesError = 108;
constexpr int kExtrasError = 109;
constexpr int kConversionError = 104;

// A refusal: the exit code, and stderr holding `message` (CLI11 adds a --help hint).
void ExpectRefused(const Outcome& o, int code, const std::string& message) {
  ASSERT_TRUE(o.exit.has_value());
  EXPECT_EQ(*o.exit, code);
  EXPECT_NE(o.err.find(message), std::string::npos) << o.err;
  EXPECT_EQ(o.out, "");
}

TEST(CmdlineTest, EveryOptionKindTakesItsValue) {
  App app{"test"};
  std::string text;
  int i = 0;
  std::int64_t i64 = 0;
  std::uint16_t u16 = 0;
  std::uint32_t u32 = 0;
  std::uint64_t u64 = 0;
  double d = 0.0;
  std::vector<std::string> words;
  std::vector<int> cpus;
  bool flag = false, plots = true;
  std::string positional;
  app.AddOption("-t,--text", text, "");
  app.AddOption("--int", i, "");
  app.AddOption("--i64", i64, "");
  app.AddOption("--u16", u16, "");
  app.AddOption("--u32", u32, "");
  app.AddOption("--u64", u64, "");
  app.AddOption("--double", d, "");
  app.AddOption("--word", words, "");
  app.AddOption("--cpus", cpus, "");
  app.AddFlag("--flag", flag, "");
  app.AddFlag("!--no-plots", plots, "");
  app.AddOption("config", positional, "");
  const Outcome o =
      Parse(app, {"-t",       "abc",   "--int",  "-7",         "--i64",      "-9000000000",
                  "--u16",    "65535", "--u32",  "4000000000", "--u64",      "18000000000000000000",
                  "--double", "2.5",   "--word", "a",          "--word",     "b",
                  "--cpus",   "1",     "3",      "--flag",     "--no-plots", "x.yaml"});
  EXPECT_FALSE(o.exit.has_value()) << o.err;
  EXPECT_EQ(text, "abc");
  EXPECT_EQ(i, -7);
  EXPECT_EQ(i64, -9000000000);
  EXPECT_EQ(u16, 65535);
  EXPECT_EQ(u32, 4000000000u);
  EXPECT_EQ(u64, 18000000000000000000u);
  EXPECT_EQ(d, 2.5);
  EXPECT_EQ(words, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(cpus, (std::vector<int>{1, 3}));
  EXPECT_TRUE(flag);
  EXPECT_FALSE(plots);
  EXPECT_EQ(positional, "x.yaml");
}

TEST(CmdlineTest, UnsetOptionsKeepTheirDefaults) {
  App app{"test"};
  std::string text = "lockstep";
  double d = 0.05;
  bool plots = true;
  app.AddOption("--text", text, "");
  app.AddOption("--double", d, "");
  app.AddFlag("!--no-plots", plots, "");
  EXPECT_FALSE(Parse(app, {}).exit.has_value());
  EXPECT_EQ(text, "lockstep");
  EXPECT_EQ(d, 0.05);
  EXPECT_TRUE(plots);
}

TEST(CmdlineTest, ValuesOfTheWrongTypeOrSizeAreRefused) {
  App app{"test"};
  std::uint16_t port = 0;
  int count = 0;
  app.AddOption("--port", port, "");
  app.AddOption("--count", count, "");
  ExpectRefused(Parse(app, {"--port", "65536"}), kConversionError, "--port");
  ExpectRefused(Parse(app, {"--count", "abc"}), kConversionError, "--count");
}

TEST(CmdlineTest, UnknownArgumentsAreRefused) {
  App app{"test"};
  ExpectRefused(Parse(app, {"--nope"}), kExtrasError,
                "The following argument was not expected: --nope");
}

TEST(CmdlineTest, ExistingFileRefusesAMissingFile) {
  const std::string file = testing::TempDir() + "cmdline_existing.yaml";
  std::ofstream(file) << "x: 1\n";
  App app{"test"};
  std::string path;
  app.AddOption("--plan", path, "").Check(Check::ExistingFile());
  EXPECT_FALSE(Parse(app, {"--plan", file}).exit.has_value());
  EXPECT_EQ(path, file);
  ExpectRefused(Parse(app, {"--plan", "/no/such/plan.yaml"}), kValidationError,
                "--plan: File does not exist: /no/such/plan.yaml");
  ExpectRefused(Parse(app, {"--plan", testing::TempDir()}), kValidationError,
                "--plan: File is actually a directory");
}

TEST(CmdlineTest, PositiveAndNonNegativeNumbers) {
  App app{"test"};
  double rate = 1.0, grace = 1.0;
  app.AddOption("--rate", rate, "").Check(Check::PositiveNumber());
  app.AddOption("--grace", grace, "").Check(Check::NonNegativeNumber());
  EXPECT_FALSE(Parse(app, {"--rate", "0.5", "--grace", "0"}).exit.has_value());
  EXPECT_EQ(rate, 0.5);
  EXPECT_EQ(grace, 0.0);
  ExpectRefused(Parse(app, {"--rate", "0"}), kValidationError,
                "--rate: Value 0 not in range 0.000000 to 17976931348623157");
  ExpectRefused(Parse(app, {"--grace", "-1"}), kValidationError,
                "--grace: Value -1 not in range 0.000000 to 17976931348623157");
}

TEST(CmdlineTest, RangesOfEachBoundType) {
  App app{"test"};
  int threads = 0;
  std::uint64_t count = 0;
  double seconds = 0.0;
  app.AddOption("--threads", threads, "").Check(Check::Range(1, 256));
  app.AddOption("--count", count, "").Check(Check::Range(std::uint64_t{100}, std::uint64_t{1000}));
  app.AddOption("--seconds", seconds, "").Check(Check::Range(1.0, 3600.0));
  const Outcome ok = Parse(app, {"--threads", "256", "--count", "100", "--seconds", "1"});
  EXPECT_FALSE(ok.exit.has_value()) << ok.err;
  EXPECT_EQ(threads, 256);
  EXPECT_EQ(count, 100u);
  EXPECT_EQ(seconds, 1.0);
  ExpectRefused(Parse(app, {"--threads", "0"}), kValidationError,
                "--threads: Value 0 not in range 1 to 256");
  ExpectRefused(Parse(app, {"--count", "1001"}), kValidationError,
                "--count: Value 1001 not in range 100 to 1000");
  ExpectRefused(Parse(app, {"--seconds", "0.5"}), kValidationError,
                "--seconds: Value 0.5 not in range 1.000000 to 3600.000000");
}

TEST(CmdlineTest, IsMemberTakesOnlyItsWords) {
  App app{"test"};
  std::string clock;
  std::vector<std::string> schedules;
  app.AddOption("--clock", clock, "").Check(Check::IsMember({"lockstep", "realtime"}));
  app.AddOption("--schedules", schedules, "").Check(Check::IsMember({"chain", "pipelined"}));
  EXPECT_FALSE(Parse(app, {"--clock", "realtime", "--schedules", "pipelined"}).exit.has_value());
  EXPECT_EQ(clock, "realtime");
  EXPECT_EQ(schedules, std::vector<std::string>{"pipelined"});
  ExpectRefused(Parse(app, {"--clock", "fast"}), kValidationError,
                "--clock: fast not in {lockstep,realtime}");
  ExpectRefused(Parse(app, {"--schedules", "chain", "--schedules", "x"}), kValidationError,
                "--schedules: x not in {chain,pipelined}");
}

TEST(CmdlineTest, RequiredNeedsAndExcludes) {
  App app{"test"};
  std::string plan, iface, udp, config;
  Option p = app.AddOption("--plan", plan, "");
  Option i = app.AddOption("-I,--interface", iface, "");
  Option u = app.AddOption("--udp", udp, "");
  app.AddOption("-c,--config", config, "").Required();
  p.Excludes(i).Excludes(u);
  i.Needs(u);
  u.Needs(i);
  EXPECT_FALSE(Parse(app, {"-c", "m.yaml", "-I", "vcan0", "--udp", "x"}).exit.has_value());
  EXPECT_EQ(iface, "vcan0");
  ExpectRefused(Parse(app, {}), kRequiredError, "--config is required");
  ExpectRefused(Parse(app, {"-c", "m", "-I", "vcan0"}), kRequiresError,
                "--interface requires --udp");
  ExpectRefused(Parse(app, {"-c", "m", "--plan", "p", "--udp", "x"}), kExcludesError,
                "--plan excludes --udp");
}

TEST(CmdlineTest, OptionGroupRequiresExactlyItsCount) {
  App app{"test"};
  std::string plan, config;
  OptionGroup source = app.AddOptionGroup("config", "where the mapping comes from");
  source.AddOption("--plan", plan, "");
  source.AddOption("-c,--config", config, "");
  source.RequireOption(1);
  EXPECT_FALSE(Parse(app, {"--plan", "p"}).exit.has_value());
  EXPECT_EQ(plan, "p");
  ExpectRefused(Parse(app, {}), kRequiredError,
                "Exactly 1 option from [--plan,-c,--config] is required");
  ExpectRefused(Parse(app, {"--plan", "p", "-c", "c"}), kRequiredError,
                "Exactly 1 option from [--plan,-c,--config] is required and 2 were given");
}

TEST(CmdlineTest, CallbackRequiredErrorFailsTheParse) {
  // A fresh command line each time: a parse leaves its values in the bound variables.
  auto parse = [](std::vector<std::string> args) {
    App app{"test"};
    std::string plan;
    bool called = false;
    app.AddOption("--plan", plan, "");
    app.Callback([&plan, &called] {
      called = true;
      if (plan.empty()) throw RequiredError("--plan, or --interface and --udp");
    });
    const Outcome o = Parse(app, std::move(args));
    EXPECT_TRUE(called);
    return o;
  };
  EXPECT_FALSE(parse({"--plan", "p"}).exit.has_value());
  ExpectRefused(parse({}), kRequiredError, "--plan, or --interface and --udp is required");
}

TEST(CmdlineTest, SubcommandsRunTheirCallbackOnlyWhenGiven) {
  App app{"front end"};
  app.RequireSubcommand(1);
  int seed = 0;
  std::string chosen;
  Command sim = app.AddSubcommand("sim", "model-in-the-loop");
  sim.AddOption("--seed", seed, "").Check(Check::Range(0, 10));
  sim.Callback([&chosen] { chosen += "sim"; });
  Command other = app.AddSubcommand("other", "something else");
  other.Callback([&chosen] { chosen += "other"; });
  EXPECT_FALSE(Parse(app, {"sim", "--seed", "3"}).exit.has_value());
  EXPECT_EQ(seed, 3);
  EXPECT_EQ(chosen, "sim");
  ExpectRefused(Parse(app, {}), kRequiredError, "A subcommand is required");
  ExpectRefused(Parse(app, {"sim", "--seed", "11"}), kValidationError,
                "--seed: Value 11 not in range 0 to 10");
  ExpectRefused(Parse(app, {"sim", "other"}), kExtrasError, "other");
}

TEST(CmdlineTest, HelpExitsZeroAndListsWhatIsNotHidden) {
  App app{"Periodic-loop timing probe"};
  double rate = 1000.0;
  std::string role, clock;
  app.AddOption("--rate", rate, "loop rate [Hz]").Check(Check::PositiveNumber());
  app.AddOption("--clock", clock, "lockstep or realtime").Check(Check::IsMember({"a", "b"}));
  app.AddOption("--role", role, "internal: dds-pong").Group("");
  app.AddOption("--in-group", role, "grouped").Group("Advanced");
  const Outcome o = Parse(app, {"--help"});
  ASSERT_TRUE(o.exit.has_value());
  EXPECT_EQ(*o.exit, 0);
  EXPECT_EQ(o.err, "");
  EXPECT_NE(o.out.find("Periodic-loop timing probe"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("--rate FLOAT:POSITIVE"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("loop rate [Hz]"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("TEXT:{a,b}"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("Advanced:"), std::string::npos) << o.out;
  EXPECT_EQ(o.out.find("--role"), std::string::npos) << o.out;
}

TEST(CmdlineTest, ValidationErrorNamesTheOption) {
  const ValidationError e("--surfaces", "unknown surface 'flap'");
  EXPECT_STREQ(e.what(), "--surfaces: unknown surface 'flap'");
}

}  // namespace app_test
}  // namespace hgv::cmdline
