#include "core/base/atomic_file.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "core/base/error.h"

namespace sk {
namespace {

std::string errno_text() { return std::strerror(errno); }

void write_all(int fd, const char* data, size_t size, const std::string& path) {
  while (size > 0) {
    ssize_t n = ::write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw Error(path, "cannot write: " + errno_text());
    }
    data += n;
    size -= static_cast<size_t>(n);
  }
}

void fsync_parent_folder(const std::filesystem::path& path) {
  auto folder = path.parent_path();
  int fd = ::open(folder.empty() ? "." : folder.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

// Temporary files are named ".<file>.sktmp-<pid>-<random>": a writer killed before its rename
// (SIGKILL, power loss) leaves one behind, and the next write to the same file removes every one
// whose process no longer runs.
std::string temp_prefix(const std::string& file) { return "." + file + ".sktmp-"; }

bool process_gone(const std::string& pid_text) {
  char* end = nullptr;
  const long pid = std::strtol(pid_text.c_str(), &end, 10);
  if (end == pid_text.c_str() || *end != '-' || pid <= 0) return false;  // not ours: leave it
  return ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
}

void remove_stale_temps(const std::string& folder, const std::string& file) {
  namespace fs = std::filesystem;
  const std::string prefix = temp_prefix(file);
  std::error_code ec;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.compare(0, prefix.size(), prefix) == 0 && process_gone(name.substr(prefix.size())))
      ::unlink(it->path().c_str());
  }
}

}  // namespace

void write_file_atomic(const std::string& path, const std::string& bytes) {
  const std::string_view piece(bytes);
  write_file_atomic(path, std::span<const std::string_view>(&piece, 1));
}

void write_file_atomic(const std::string& path, std::span<const std::string_view> pieces) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  // Hidden temp name in the same folder, so rename() is atomic (same file system).
  // (Built with snprintf: GCC 12 -O3 reports a false -Wrestrict on std::string concatenation.)
  const std::string folder = target.parent_path().empty() ? "." : target.parent_path().string();
  const std::string file = target.filename().string();
  remove_stale_temps(folder, file);
  const std::string prefix = temp_prefix(file);
  std::vector<char> name(folder.size() + prefix.size() + 40);
  std::snprintf(name.data(), name.size(), "%s/%s%ld-XXXXXX", folder.c_str(), prefix.c_str(),
                static_cast<long>(::getpid()));
  int fd = ::mkstemp(name.data());
  if (fd < 0) throw Error(path, "cannot create a temporary file next to it: " + errno_text());
  const std::string temp(name.data());
  try {
    for (const std::string_view piece : pieces) write_all(fd, piece.data(), piece.size(), path);
    struct stat existing {};
    // Keep the permissions of a file being replaced; new files get the usual 0644.
    ::fchmod(fd, ::stat(path.c_str(), &existing) == 0 ? (existing.st_mode & 07777) : 0644);
    if (::fsync(fd) != 0) throw Error(path, "cannot flush to disk: " + errno_text());
    if (::close(fd) != 0) {
      fd = -1;
      throw Error(path, "cannot close: " + errno_text());
    }
    fd = -1;
    if (::rename(temp.c_str(), path.c_str()) != 0)
      throw Error(path, "cannot replace: " + errno_text());
  } catch (...) {
    if (fd >= 0) ::close(fd);
    ::unlink(temp.c_str());
    throw;
  }
  fsync_parent_folder(target);
}

void write_file_atomic(const std::string& path, const std::function<void(std::ostream&)>& writer) {
  std::ostringstream buffer;
  writer(buffer);
  if (!buffer) throw Error(path, "cannot format the output");
  write_file_atomic(path, buffer.str());
}

std::string read_file_bytes(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw Error(path, "is a folder, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path, std::string("cannot open: ") + std::strerror(errno));
  std::ostringstream data;
  data << in.rdbuf();
  if (in.bad()) throw Error(path, "read error");
  return data.str();
}

bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  return std::filesystem::equivalent(a, b, ec) && !ec;
}

}  // namespace sk
