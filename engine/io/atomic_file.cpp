#include "io/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "io/output_path.h"

namespace glow {

std::string temporaryPathFor(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  const std::filesystem::path p(path);
  return (p.parent_path() / ("." + p.filename().string() + ".tmp" + std::to_string(getpid()) + "_" +
                             std::to_string(counter++)))
      .string();
}

void commitTemporaryFile(const std::string& tempPath, const std::string& path) {
  // fsync the data before the rename so a crash cannot leave an empty file under the final name.
  const int fd = ::open(tempPath.c_str(), O_RDONLY);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
  try {
    requireReplaceable(path);  // rename would replace a symlink (/dev/stdout) or a device node itself
  } catch (...) {
    std::remove(tempPath.c_str());
    throw;
  }
  if (std::rename(tempPath.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tempPath.c_str());
    throw GlowError("cannot write " + path + ": " + why);
  }
}

void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  requireReplaceable(path);  // before writing anything; again at the rename
  const std::string temp = temporaryPathFor(path);
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) throw GlowError("cannot write " + path + ": " + std::strerror(errno));
    try {
      write(out);
    } catch (...) {
      out.close();
      std::remove(temp.c_str());
      throw;
    }
    out.flush();
    if (!out) {
      const std::string why = std::strerror(errno);
      out.close();
      std::remove(temp.c_str());
      throw GlowError("cannot write " + path + ": " + why + " (disk full?)");
    }
  }
  commitTemporaryFile(temp, path);
}

std::string readTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw GlowError(path + ": cannot open: " + std::strerror(errno));
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw GlowError(path + ": read error");
  return ss.str();
}

}  // namespace glow
