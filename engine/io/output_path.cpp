#include "io/output_path.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include "core/error.h"
#include "io/atomic_file.h"

namespace glow {

namespace {

std::string fileKind(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  if (S_ISFIFO(mode)) return "a pipe (FIFO)";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

std::string extensionList(std::initializer_list<const char*> extensions) {
  std::string list;
  size_t i = 0;
  for (const char* e : extensions) {
    if (i > 0) list += i + 1 == extensions.size() ? " or " : ", ";
    list += e;
    ++i;
  }
  return list;
}

}  // namespace

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

void requireReplaceable(const std::string& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) {
    if (errno == ENOENT) return;  // a new name (a missing folder is the writer's error)
    throw GlowError("cannot write " + path + ": " + std::strerror(errno));
  }
  if (S_ISREG(st.st_mode)) return;
  const std::string rule = "; glow writes only a new file or over a regular file";
  if (S_ISLNK(st.st_mode)) {
    std::error_code ec;
    const std::string target = std::filesystem::read_symlink(path, ec).string();
    throw GlowError("cannot write " + path + ": it is a symbolic link" + (ec ? "" : " to " + target) + rule +
                    " (name the file itself)");
  }
  throw GlowError("cannot write " + path + ": it is " + fileKind(st.st_mode) + rule);
}

void requireOutputPath(const std::string& path, std::initializer_list<const char*> extensions) {
  if (path.empty()) throw GlowError("no output file name given");
  if (path == "-")
    throw GlowError("cannot write \"-\": glow writes files, not standard output (name a file; --json puts the "
                    "summary on standard output)");
  if (extensions.size() > 0) {
    const std::string ext = lowerExtension(path);
    bool known = false;
    for (const char* e : extensions) known = known || ext == e;
    if (!known)
      throw GlowError("cannot write " + path + ": the name must end in " + extensionList(extensions) +
                      " (the extension decides the file's format)");
  }
  requireReplaceable(path);
  // Whether the folder takes a new file is known only by making one (permissions, a read-only
  // file system, quotas): the temporary name the writer will use, removed at once.
  const std::string probe = temporaryPathFor(path);
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
  if (fd < 0) {
    const std::string folder = std::filesystem::path(path).parent_path().string();
    throw GlowError("cannot write " + path + ": " + std::strerror(errno) + " (in the folder " +
                    (folder.empty() ? std::string(".") : folder) + ")");
  }
  ::close(fd);
  ::unlink(probe.c_str());
}

}  // namespace glow
