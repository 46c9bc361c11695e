#include "io/file_access.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include "core/error.h"
#include "core/memory_budget.h"
#include "core/utf8.h"

namespace glow {

namespace {

std::string kindOf(mode_t mode) {
  if (S_ISREG(mode)) return "a regular file";
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

// Closes a descriptor on every path out of a function.
struct Descriptor {
  int fd = -1;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

std::string displayPath(const std::string& path) { return escapeInvalidUtf8(path); }

void failPath(const std::string& path, const std::string& reason) {
  throw GlowError(displayPath(path) + ": " + reason);
}

PathKind pathKind(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    if (errno == ENOENT || errno == ENOTDIR) return PathKind::Missing;
    failPath(path, std::strerror(errno));
  }
  if (S_ISREG(st.st_mode)) return PathKind::RegularFile;
  if (S_ISDIR(st.st_mode)) return PathKind::Directory;
  return PathKind::Other;
}

std::string describeKind(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return std::strerror(errno);
  return kindOf(st.st_mode);
}

std::string readRegularFile(const std::string& path, uint64_t maxBytes, const std::string& what) {
  if (path.empty()) throw GlowError("the " + what + " path is empty");
  // O_NONBLOCK: opening a FIFO must not wait for a writer (it is refused just below).
  Descriptor file{::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK)};
  if (file.fd < 0) {
    if (errno == ENOENT) failPath(path, what + " not found");
    failPath(path, "cannot open the " + what + ": " + std::strerror(errno));
  }
  struct stat st {};
  if (::fstat(file.fd, &st) != 0) failPath(path, "cannot read the " + what + ": " + std::strerror(errno));
  if (!S_ISREG(st.st_mode)) failPath(path, "the " + what + " is not a regular file (" + kindOf(st.st_mode) + ")");
  const uint64_t size = static_cast<uint64_t>(st.st_size);
  if (size > maxBytes)
    failPath(path, "the " + what + " is " + formatBytes(size) + "; the limit is " + formatBytes(maxBytes));
  requireMemory(size, displayPath(path) + ": reading the " + what);
  std::string content;
  content.resize(static_cast<size_t>(size));
  size_t used = 0;
  for (;;) {
    // A file can grow while it is read (or report size 0, like those in /proc): read to its end,
    // but never past the bound.
    if (used == content.size()) {
      if (content.size() > maxBytes)
        failPath(path, "the " + what + " is larger than the limit of " + formatBytes(maxBytes));
      content.resize(std::min<uint64_t>(maxBytes + 1, std::max<size_t>(4096, content.size() * 2)));
    }
    const ssize_t n = ::read(file.fd, content.data() + used, content.size() - used);
    if (n < 0) {
      if (errno == EINTR) continue;
      failPath(path, "cannot read the " + what + ": " + std::strerror(errno));
    }
    if (n == 0) break;
    used += static_cast<size_t>(n);
  }
  if (used > maxBytes) failPath(path, "the " + what + " is larger than the limit of " + formatBytes(maxBytes));
  content.resize(used);
  return content;
}

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

std::string absolutePath(const std::string& path) {
  std::error_code ec;
  const std::filesystem::path absolute = std::filesystem::absolute(path, ec);
  if (ec) failPath(path, "cannot make the path absolute: " + ec.message());
  return absolute.lexically_normal().string();
}

std::vector<DirectoryEntry> listDirectory(const std::string& folder) {
  std::vector<DirectoryEntry> entries;
  DIR* dir = ::opendir(folder.c_str());
  if (!dir) return entries;
  while (const dirent* e = ::readdir(dir)) {
    const std::string name = e->d_name;
    if (name == "." || name == "..") continue;
    struct stat st {};
    // Follows links; a dangling link or a loop is left out rather than shown and failing later.
    if (::fstatat(dirfd(dir), e->d_name, &st, 0) != 0) continue;
    entries.push_back({name, S_ISDIR(st.st_mode)});
  }
  ::closedir(dir);
  return entries;
}

}  // namespace glow
