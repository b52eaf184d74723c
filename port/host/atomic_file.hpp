// Files that are either what they were or wholly what was written: every
// host writer (scenes, plans, pictures, CSV, OBJ) writes into a temporary
// file in the target's directory, flushes and fsyncs it, then renames it
// over the target. A write that fails midway (full disk, `ulimit -f`, a
// killed process) leaves the previous file in place and no temporary behind
// (except after a kill: then a `.NAME.tmp-XXXXXX` next to it).
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

namespace namo::port::host {

class AtomicFile {
 public:
  AtomicFile() = default;
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();  // an uncommitted temporary file is removed

  // Creates the temporary file next to `path`. false with `error` set.
  [[nodiscard]] bool open(const std::string& path, std::string& error);
  // The open temporary file for fprintf-style writers (null when not open).
  [[nodiscard]] std::FILE* file() const { return m_file; }
  // Appends bytes; false once any write has failed (commit then reports it).
  bool write(std::string_view bytes);
  // Flush, fsync, close and rename onto the target; on any failure the
  // temporary file is removed, the target untouched, and `error` says why.
  [[nodiscard]] bool commit(std::string& error);
  // Drops the temporary file; the target stays as it was.
  void discard();

 private:
  std::FILE* m_file = nullptr;
  std::string m_path;
  std::string m_temp;
  int m_writeErrno = 0;  // first failed write's errno
};

// Writes `bytes` to `path` through an AtomicFile.
[[nodiscard]] bool writeFileAtomically(const std::string& path, std::string_view bytes, std::string& error);

}  // namespace namo::port::host
