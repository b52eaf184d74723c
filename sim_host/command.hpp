// Subcommands of the host program `namo`. Each file sim_host/commands/NAME.cpp
// defines `void registerCommand_NAME(CLI::App& app)`, which adds its
// subcommand and a callback; the build generates the list (see CMakeLists).
// A callback reports its exit code through setExitCode().
#pragma once

#include <CLI/CLI.hpp>

namespace namo::sim_host {

// Exit codes shared by every subcommand.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;   // ran, but the answer is "no" (e.g. a check failed)
inline constexpr int kExitBadInput = 2;  // malformed or impossible input
inline constexpr int kExitNoPlan = 3;
inline constexpr int kExitBudget = 4;

void setExitCode(int code);
[[nodiscard]] int exitCode();

}  // namespace namo::sim_host
