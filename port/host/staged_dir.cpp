#include "port/host/staged_dir.hpp"

#include <stdlib.h>  // mkdtemp

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <vector>

namespace namo::port::host {

namespace fs = std::filesystem;

namespace {

// `.NAME.KIND-XXXXXX` next to target; "" (errno set) on failure.
std::string makeSibling(const fs::path& target, const char* kind) {
  const fs::path parent = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  const std::string pattern = (parent / ("." + target.filename().string() + "." + kind + "-XXXXXX")).string();
  std::vector<char> buf(pattern.begin(), pattern.end());
  buf.push_back('\0');
  if (::mkdtemp(buf.data()) == nullptr) return "";
  return buf.data();
}

}  // namespace

StagedDirectory::~StagedDirectory() { discard(); }

bool StagedDirectory::open(const std::string& target, bool replace, const std::string& marker, std::string& error) {
  discard();
  fs::path t(target);
  while (!t.empty() && t.filename().empty()) t = t.parent_path();  // "run/" -> "run"
  if (t.empty() || t.filename() == "." || t.filename() == "..") {
    error = "'" + target + "': name a new directory";
    return false;
  }
  m_target = t.string();
  std::error_code ec;
  const fs::file_status st = fs::status(t, ec);
  if (fs::exists(st)) {
    if (!fs::is_directory(st)) {
      error = m_target + ": exists and is not a directory";
      return false;
    }
    const bool empty = fs::is_empty(t, ec);
    if (!empty && !replace) {
      error = m_target + ": exists and is not empty (--force replaces it once the new one is complete)";
      return false;
    }
    if (!empty && !fs::exists(t / marker, ec)) {
      error = m_target + ": has no " + marker + ", so it is not an output of this command; not replacing it";
      return false;
    }
  }
  m_temp = makeSibling(t, "tmp");
  if (m_temp.empty()) {
    error = m_target + ": cannot create a directory beside it (" + std::strerror(errno) + ")";
    return false;
  }
  m_temp += "/";
  return true;
}

bool StagedDirectory::commit(std::string& error) {
  if (m_temp.empty()) {
    error = m_target + ": nothing to commit";
    return false;
  }
  const std::string temp = m_temp.substr(0, m_temp.size() - 1);
  std::error_code ec;
  std::string old;
  if (fs::exists(m_target, ec)) {
    // rename(2) cannot replace a non-empty directory: move the old one away.
    old = makeSibling(m_target, "old");
    if (old.empty() || std::rename(m_target.c_str(), (old + "/x").c_str()) != 0) {
      error = m_target + ": cannot move the old directory away (" + std::strerror(errno) + ")";
      if (!old.empty()) fs::remove_all(old, ec);
      return false;
    }
  }
  if (std::rename(temp.c_str(), m_target.c_str()) != 0) {
    error = m_target + ": cannot move the new directory into place (" + std::strerror(errno) + ")";
    if (!old.empty()) (void)std::rename((old + "/x").c_str(), m_target.c_str());
    if (!old.empty()) fs::remove_all(old, ec);
    return false;
  }
  m_temp.clear();
  if (!old.empty()) fs::remove_all(old, ec);
  return true;
}

void StagedDirectory::discard() {
  if (m_temp.empty()) return;
  std::error_code ec;
  fs::remove_all(m_temp, ec);
  m_temp.clear();
}

}  // namespace namo::port::host
