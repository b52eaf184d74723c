#include "port/host/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace namo::port::host {

namespace {

std::string directoryOf(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

std::string baseNameOf(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// The mode a plain fopen(path, "w") would give (mkstemp makes 0600).
mode_t defaultMode() {
  const mode_t mask = ::umask(0);
  ::umask(mask);
  return static_cast<mode_t>(0666 & ~mask);
}

}  // namespace

AtomicFile::~AtomicFile() { discard(); }

bool AtomicFile::open(const std::string& path, std::string& error) {
  discard();
  if (path.empty() || path.back() == '/') {
    error = "'" + path + "': not a file name";
    return false;
  }
  m_path = path;
  m_writeErrno = 0;
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    // A device or pipe (/dev/stdout, /dev/null, a fifo): written in place,
    // there is no file to keep.
    m_file = std::fopen(path.c_str(), "wb");
    if (m_file == nullptr) {
      error = path + ": cannot write (" + std::strerror(errno) + ")";
      return false;
    }
    return true;
  }
  const std::string dir = directoryOf(path);
  std::string pattern = dir + "/." + baseNameOf(path) + ".tmp-XXXXXX";
  std::vector<char> buf(pattern.begin(), pattern.end());
  buf.push_back('\0');
  const int fd = ::mkstemp(buf.data());
  if (fd < 0) {
    error = path + ": cannot write (" + std::strerror(errno) + ")";
    return false;
  }
  (void)::fchmod(fd, defaultMode());
  m_temp = buf.data();
  m_file = ::fdopen(fd, "wb");
  if (m_file == nullptr) {
    error = path + ": cannot write (" + std::strerror(errno) + ")";
    ::close(fd);
    ::unlink(m_temp.c_str());
    m_temp.clear();
    return false;
  }
  return true;
}

bool AtomicFile::write(std::string_view bytes) {
  if (m_file == nullptr) return false;
  if (bytes.empty() || std::fwrite(bytes.data(), 1, bytes.size(), m_file) == bytes.size()) return true;
  if (m_writeErrno == 0) m_writeErrno = errno != 0 ? errno : EIO;
  return false;
}

bool AtomicFile::commit(std::string& error) {
  if (m_file == nullptr) {
    error = m_path + ": not open for writing";
    return false;
  }
  bool ok = std::fflush(m_file) == 0 && !std::ferror(m_file);
  int err = ok ? 0 : (m_writeErrno != 0 ? m_writeErrno : errno);
  if (ok && !m_temp.empty() && ::fsync(::fileno(m_file)) != 0) {
    ok = false;
    err = errno;
  }
  if (std::fclose(m_file) != 0 && ok) {
    ok = false;
    err = errno;
  }
  m_file = nullptr;
  if (m_temp.empty()) {  // written in place
    if (!ok) error = m_path + ": write failed (" + std::strerror(err != 0 ? err : EIO) + ")";
    return ok;
  }
  if (ok && std::rename(m_temp.c_str(), m_path.c_str()) != 0) {
    ok = false;
    err = errno;
  }
  if (!ok) {
    error = m_path + ": write failed (" + std::strerror(err != 0 ? err : EIO) + "); the previous file is unchanged";
    ::unlink(m_temp.c_str());
    m_temp.clear();
    return false;
  }
  m_temp.clear();
  // The rename itself survives a power cut once the directory is synced.
  const int dfd = ::open(directoryOf(m_path).c_str(), O_RDONLY | O_DIRECTORY);
  if (dfd >= 0) {
    (void)::fsync(dfd);
    ::close(dfd);
  }
  return true;
}

void AtomicFile::discard() {
  if (m_file != nullptr) {
    std::fclose(m_file);
    m_file = nullptr;
  }
  if (!m_temp.empty()) {
    ::unlink(m_temp.c_str());
    m_temp.clear();
  }
}

bool writeFileAtomically(const std::string& path, std::string_view bytes, std::string& error) {
  AtomicFile f;
  if (!f.open(path, error)) return false;
  (void)f.write(bytes);
  return f.commit(error);
}

}  // namespace namo::port::host
