#include "io/atomic_file.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <climits>
#include <cstdlib>
#include <fstream>
#include <vector>
#include <cstring>
#include <filesystem>
#include <memory>
#include <streambuf>

#include "core/error.h"
#include "core/interrupt.h"
#include "io/file_access.h"

namespace glow {

namespace {

std::string folderOf(const std::string& path) {
  const std::string parent = std::filesystem::path(path).parent_path().string();
  return parent.empty() ? "." : parent;
}

// The temporaries of `target` start with this; the name is shortened so that the temporary's
// own name stays within NAME_MAX (255 bytes) however long the target's is.
std::string temporaryPrefix(const std::string& target) {
  return "." + std::filesystem::path(target).filename().string().substr(0, 200) + ".tmp";
}

[[noreturn]] void refuse(const std::string& path, const std::string& why) {
  failPath(path, why + "; an output only replaces a regular file or creates a new one");
}

void syncFolder(const std::string& folder) {
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);  // makes the rename durable; a folder that cannot be synced is no reason to fail
  ::close(fd);
}

}  // namespace

namespace {
bool isSystemPath(const std::string& path) {
  const std::string absolute = std::filesystem::path(path).is_absolute() ? path : absolutePath(path);
  for (const char* prefix : {"/dev/", "/proc/", "/sys/"})
    if (absolute.rfind(prefix, 0) == 0) return true;
  return false;
}

// True when a hop of the symbolic link chain from `path` lands in a system path (a link to
// /dev/stdout resolves through /proc/self/fd to whatever standard output is, a file included).
bool linkChainEntersSystemPath(const std::string& path) {
  std::filesystem::path at = path;
  for (int hop = 0; hop < 40; ++hop) {
    std::error_code ec;
    if (!std::filesystem::is_symlink(at, ec)) return false;
    std::filesystem::path next = std::filesystem::read_symlink(at, ec);
    if (ec) return false;
    if (next.is_relative()) next = at.parent_path() / next;
    if (isSystemPath(next.lexically_normal().string())) return true;
    at = next;
  }
  return false;
}
}  // namespace

std::string resolveOutputPath(const std::string& path) {
  if (path.empty()) throw GlowError("the output path is empty");
  if (path == "-")
    failPath(path, "writing to standard output is not supported (outputs are written to a temporary file and "
                   "renamed); give a file name (--json puts a command's summary on standard output)");
  // /dev/stdout and its kind: devices, or links into /proc/self/fd, never files to replace.
  if (isSystemPath(path)) refuse(path, "it is a system path (/dev, /proc, /sys)");
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) {
    if (errno != ENOENT) failPath(path, std::strerror(errno));
    const std::string folder = folderOf(path);
    if (pathKind(folder) != PathKind::Directory) failPath(path, "the folder " + displayPath(folder) + " does not exist");
    return path;
  }
  if (S_ISREG(st.st_mode)) return path;
  if (!S_ISLNK(st.st_mode)) refuse(path, "it is " + describeKind(path));
  if (linkChainEntersSystemPath(path)) refuse(path, "it is a symbolic link into a system path (/dev, /proc, /sys)");
  struct stat target {};
  if (::stat(path.c_str(), &target) != 0) {
    if (errno == ENOENT) refuse(path, "it is a symbolic link to a missing file");
    failPath(path, std::strerror(errno));
  }
  if (!S_ISREG(target.st_mode)) refuse(path, "it is a symbolic link to " + describeKind(path));
  char resolved[PATH_MAX];
  if (!::realpath(path.c_str(), resolved)) failPath(path, std::strerror(errno));
  return resolved;
}

std::string outputFormat(const std::string& path, std::initializer_list<const char*> formats, const std::string& option) {
  const std::string ext = lowerExtension(path);
  std::string list;
  size_t i = 0;
  for (const char* format : formats) {
    if (ext == format) return ext;
    list += (i == 0 ? "" : i + 1 == formats.size() ? " or " : ", ") + std::string(format);
    ++i;
  }
  failPath(path, (option.empty() ? "" : option + ": ") + "the format comes from the extension, which must be " + list);
}

void checkOutputWritable(const std::string& path, std::initializer_list<const char*> formats, const std::string& option) {
  resolveOutputPath(path);  // what the name is first: "-o /dev/stdout" is refused as such
  if (formats.size() > 0) outputFormat(path, formats, option);
  TemporaryFile probe(path);  // a file made in the folder, and removed
  probe.discard();
}

int removeStaleTemporaries(const std::string& target) {
  const std::string folder = folderOf(target), prefix = temporaryPrefix(target);
  DIR* dir = ::opendir(folder.c_str());
  if (!dir) return 0;
  int removed = 0;
  while (const dirent* e = ::readdir(dir)) {
    if (std::strncmp(e->d_name, prefix.c_str(), prefix.size()) != 0) continue;
    const int fd = ::openat(dirfd(dir), e->d_name, O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) continue;
    struct stat open {}, named {};
    // Unlocked: its writer is gone (a lock dies with its process, kill -9 included). Locked: a
    // write in progress, left alone.
    if (::fstat(fd, &open) == 0 && S_ISREG(open.st_mode) && ::flock(fd, LOCK_EX | LOCK_NB) == 0 &&
        ::fstatat(dirfd(dir), e->d_name, &named, AT_SYMLINK_NOFOLLOW) == 0 && named.st_ino == open.st_ino &&
        named.st_dev == open.st_dev && ::unlinkat(dirfd(dir), e->d_name, 0) == 0)
      ++removed;
    ::close(fd);
  }
  ::closedir(dir);
  return removed;
}

TemporaryFile::TemporaryFile(const std::string& outputPath) : output_(outputPath) {
  target_ = resolveOutputPath(outputPath);
  removeStaleTemporaries(target_);
  static std::atomic<unsigned> counter{0};
  const std::filesystem::path folder = folderOf(target_);
  for (;;) {
    temp_ = (folder / (temporaryPrefix(target_) + std::to_string(::getpid()) + "_" + std::to_string(counter++))).string();
    fd_ = ::open(temp_.c_str(), O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd_ < 0) {
      if (errno == EEXIST) continue;
      failPath(outputPath, "cannot create a file in " + displayPath(folder.string()) + ": " + std::strerror(errno));
    }
    ::flock(fd_, LOCK_EX);
    // Another writer's clean-up may have taken the fresh, not yet locked file for a stale one.
    struct stat st {};
    if (::fstat(fd_, &st) == 0 && st.st_nlink > 0) break;
    ::close(fd_);
  }
}

TemporaryFile::~TemporaryFile() { discard(); }

void TemporaryFile::discard() {
  if (done_) return;
  done_ = true;
  ::unlink(temp_.c_str());
  ::close(fd_);
}

void TemporaryFile::write(const void* data, size_t size) {
  constexpr size_t kChunk = size_t(1) << 20;
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    throwIfInterrupted();
    const ssize_t n = ::write(fd_, p, std::min(size, kChunk));
    if (n < 0) {
      if (errno == EINTR) continue;
      failPath(output_, std::string("cannot write: ") + std::strerror(errno));
    }
    p += n;
    size -= static_cast<size_t>(n);
  }
}

void TemporaryFile::commit() {
  if (done_) throw GlowError("internal: " + displayPath(output_) + " committed twice");
  if (::fsync(fd_) != 0) failPath(output_, std::string("cannot write: ") + std::strerror(errno));
  // After the fsync, which can take a while for a big file: a signal that came during it still
  // stops the rename (the destructor removes the temporary as Interrupted unwinds). What is left
  // between this check and the rename is a few system calls.
  throwIfInterrupted();
  // The rules once more, on what is at the name now: rename(2) replaces whatever entry is there.
  struct stat old {};
  if (::lstat(target_.c_str(), &old) != 0) {
    if (errno != ENOENT) failPath(output_, std::string("cannot write: ") + std::strerror(errno));
  } else if (S_ISLNK(old.st_mode)) {
    refuse(output_, "it became a symbolic link while it was written");
  } else if (!S_ISREG(old.st_mode)) {
    refuse(output_, "it became " + describeKind(target_) + " while it was written");
  } else {
    ::fchmod(fd_, old.st_mode & 07777);
  }
  if (::rename(temp_.c_str(), target_.c_str()) != 0) failPath(output_, std::string("cannot write: ") + std::strerror(errno));
  done_ = true;
  ::close(fd_);
  syncFolder(folderOf(target_));
}

namespace {

// An ostream's buffer over a TemporaryFile: its write errors and Interrupted reach the caller
// as they are (the stream rethrows them: exceptions(badbit)).
class TemporaryFileBuffer : public std::streambuf {
 public:
  explicit TemporaryFileBuffer(TemporaryFile& file) : file_(file) { setp(buffer_, buffer_ + sizeof buffer_); }
  int sync() override {
    file_.write(pbase(), static_cast<size_t>(pptr() - pbase()));
    setp(buffer_, buffer_ + sizeof buffer_);
    return 0;
  }
  int_type overflow(int_type c) override {
    sync();
    if (!traits_type::eq_int_type(c, traits_type::eof())) sputc(traits_type::to_char_type(c));
    return traits_type::not_eof(c);
  }

 private:
  TemporaryFile& file_;
  char buffer_[1 << 16];
};

}  // namespace

void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  TemporaryFile temp(path);
  {
    auto buffer = std::make_unique<TemporaryFileBuffer>(temp);
    std::ostream out(buffer.get());
    out.exceptions(std::ios::badbit);
    write(out);
    out.flush();
  }
  temp.commit();
}

void copyFileAtomically(const std::string& from, const std::string& to) {
  std::ifstream in(from, std::ios::binary);
  if (!in) throw GlowError("cannot read " + from);
  TemporaryFile out(to);
  std::vector<char> chunk(1 << 20);
  while (in.read(chunk.data(), static_cast<std::streamsize>(chunk.size())) || in.gcount() > 0)
    out.write(chunk.data(), static_cast<size_t>(in.gcount()));
  if (in.bad()) throw GlowError("cannot read " + from);
  out.commit();
}

std::string readTextFile(const std::string& path) { return readRegularFile(path, kMaxPresetBytes, "file"); }

}  // namespace glow
