// Subcommands of the host program `namo`. Each file sim_host/commands/NAME.cpp
// defines `void registerCommand_NAME(CLI::App& app)`, which adds its
// subcommand and a callback; the build generates the list (see CMakeLists).
// A callback reports its exit code through setExitCode().
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <string_view>

namespace namo::sim_host {

// The exit-code contract of every subcommand (README, spec/scene-plan.md,
// each --help; tests/cli pins it per subcommand).
inline constexpr int kExitOk = 0;
// The answer is "no": `check` (the plan breaks a rule), `replay` and
// `selftest` (the hash differs), `track` (a label disagrees with the file).
inline constexpr int kExitDiffers = 1;
inline constexpr int kExitBadInput = 2;         // a file or flag value is malformed or impossible (named)
inline constexpr int kExitNoPlan = 3;           // no plan / no solution exists
inline constexpr int kExitBudget = 4;           // a work budget, iteration cap, time limit or capacity ran out
inline constexpr int kExitExecutionFailed = 5;  // `sim`: collided, replans exhausted, goal not reached

// One paragraph for each subcommand's --help.
inline constexpr const char* kExitCodeHelp =
    "Exit codes: 0 success; 1 the answer is no (check: a rule is broken; replay, selftest: the hash differs; "
    "track: a label is wrong); 2 bad input (a file or flag, named on stderr); 3 no plan exists; 4 a budget, "
    "iteration cap, time limit or capacity ran out; 5 execution failed (sim: collision, replans exhausted, goal "
    "not reached).\n";

// Ranges of the program's own flags and values, so that every command ends
// in bounded time and never computes with values the math does not support
// (`namo limits` prints them with the capacities of core/common/limits.hpp).
inline constexpr long long kMaxPlanBudget = 100000000;  // plan --budget: about 20 s of search
inline constexpr long long kDefaultWalkBudget = 20000;  // walk --budget per lattice query ...
inline constexpr long long kMaxWalkBudget = 1000000;    // ... and its largest value
inline constexpr long long kMaxIkIterations = 100000;   // ik --max-iterations: about 0.3 s
inline constexpr double kMaxJointValue = 1.0e4;         // fk and ik values [rad] or [m]
inline constexpr double kMaxSimTime = 7200.0;           // sim --max-time [s]

void setExitCode(int code);
[[nodiscard]] int exitCode();

// "namo SUB: error: WHAT" on stderr (WHAT names the file, line, field or flag).
void reportError(std::string_view subcommand, std::string_view what);
// reportError, then the exit code `code`.
void fail(std::string_view subcommand, int code, std::string_view what);

// Adds the exit-code paragraph to a subcommand's --help.
void describeExitCodes(CLI::App* subcommand);

// Flag validators that refuse NaN and infinities as well as values outside
// [lo, hi] (CLI::Range lets NaN through), with the range in the message.
[[nodiscard]] CLI::Validator finiteIn(double lo, double hi);
[[nodiscard]] CLI::Validator integerIn(long long lo, long long hi);
// "[lo, hi]" as those messages print it.
[[nodiscard]] std::string rangeText(double lo, double hi);

// True when `output` names the same file as `input` (existing or not:
// "./s.json" and "s.json" are the same). Writing a result over an input
// is refused by every subcommand.
[[nodiscard]] bool sameFile(const std::string& output, const std::string& input);

}  // namespace namo::sim_host
