// An output directory that appears whole or not at all: the files go into a
// temporary sibling directory (`.NAME.tmp-XXXXXX`), which replaces the
// target only once everything is written (`namo sim -o RUN_DIR`, `namo walk
// -o DIR`). An existing non-empty target is refused unless `replace` is set,
// and even then only when it holds `marker` (a file every such directory
// has, e.g. run.txt), so a mistyped -o never deletes an unrelated folder.
// A killed process leaves the temporary sibling, never a half-written target.
#pragma once

#include <string>

namespace namo::port::host {

class StagedDirectory {
 public:
  StagedDirectory() = default;
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;
  ~StagedDirectory();  // an uncommitted temporary directory is removed

  // Checks the target and creates the temporary directory. false with
  // `error` naming the target and why.
  [[nodiscard]] bool open(const std::string& target, bool replace, const std::string& marker, std::string& error);
  // Where to write: the temporary directory, with a trailing '/'.
  [[nodiscard]] const std::string& path() const { return m_temp; }
  // Moves the temporary directory onto the target (the old target, if any,
  // is renamed away first and deleted after). false with `error`.
  [[nodiscard]] bool commit(std::string& error);
  void discard();

 private:
  std::string m_target;
  std::string m_temp;
};

}  // namespace namo::port::host
