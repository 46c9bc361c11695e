#include "document/recovery.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "io/atomic_file.h"
#include "io/file_access.h"
#include "core/json_reader.h"
#include "core/local_time.h"
#include "io/preset.h"

namespace glow {

namespace {

constexpr const char* kFormat = "glow-recovery";

// True when another process holds the lock of `lockFile` (its editor is running).
bool lockHeld(const std::string& lockFile) {
  const int fd = ::open(lockFile.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool held = ::flock(fd, LOCK_EX | LOCK_NB) != 0;
  ::close(fd);
  return held;
}

std::string stem(const std::string& file) { return std::filesystem::path(file).stem().string(); }

}  // namespace

std::string RecoverySession::defaultFolder() {
  const char* state = std::getenv("XDG_STATE_HOME");
  const char* home = std::getenv("HOME");
  const std::filesystem::path base =
      state && *state ? std::filesystem::path(state) : (home && *home ? std::filesystem::path(home) / ".local/state" : "/tmp");
  return (base / "glow" / "recovery").string();
}

RecoverySession::RecoverySession(std::string folder) : folder_(std::move(folder)) {
  std::error_code ec;
  std::filesystem::create_directories(folder_, ec);
  const std::string name = std::to_string(::getpid());
  file_ = (std::filesystem::path(folder_) / (name + ".json")).string();
  lockFile_ = (std::filesystem::path(folder_) / (name + ".lock")).string();
  lock_ = ::open(lockFile_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0600);
  if (lock_ < 0 || ::flock(lock_, LOCK_EX | LOCK_NB) != 0)
    error_ = "autosave is off: cannot use " + displayPath(folder_) + ": " + std::strerror(errno);
}

RecoverySession::~RecoverySession() {
  if (lock_ < 0) return;
  if (finished_) ::unlink(lockFile_.c_str());
  ::close(lock_);  // the lock goes with it; the recovery file stays unless finished
}

std::vector<RecoveredScene> RecoverySession::leftOver() const {
  std::vector<std::pair<time_t, RecoveredScene>> found;
  DIR* dir = ::opendir(folder_.c_str());
  if (!dir) return {};
  while (const dirent* e = ::readdir(dir)) {
    const std::string name = e->d_name;
    if (name.size() < 6 || name.substr(name.size() - 5) != ".json") continue;
    const std::string file = (std::filesystem::path(folder_) / name).string();
    if (file == file_ || lockHeld((std::filesystem::path(folder_) / (stem(name) + ".lock")).string())) continue;
    try {
      const Json j = parseJsonText(readRegularFile(file, kMaxPresetBytes, "recovery file"), JsonSource{file});
      if (j.value("format", "") != kFormat) continue;
      RecoveredScene r;
      r.file = file;
      r.documentPath = j.value("document", "");
      r.baseDir = j.value("base_dir", ".");
      r.savedAt = j.value("saved_at", "");
      r.presetText = toJsonText(j.at("preset"), 2);
      struct stat st {};
      ::stat(file.c_str(), &st);
      found.emplace_back(st.st_mtime, std::move(r));
    } catch (const std::exception&) {
      // Damaged or not ours: not offered (a restore must never be a second failure).
    }
  }
  ::closedir(dir);
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<RecoveredScene> out;
  for (auto& f : found) out.push_back(std::move(f.second));
  return out;
}

void RecoverySession::discard(const RecoveredScene& scene) const {
  ::unlink(scene.file.c_str());
  const std::string lock = (std::filesystem::path(scene.file).parent_path() / (stem(scene.file) + ".lock")).string();
  if (!lockHeld(lock)) ::unlink(lock.c_str());
}

bool RecoverySession::autosave(const SceneDocument& document) {
  if (lock_ < 0) return false;
  if (!document.dirty()) {
    // Saved since the last autosave: the preset holds it all, and an older autosave offered after
    // a crash would be a step back from what was saved.
    if (!lastText_.empty()) ::unlink(file_.c_str());
    lastText_.clear();
    return true;
  }
  const Json preset = presetToJson(document.scene());
  const std::string text = toJsonText(preset);
  if (text == lastText_) return true;
  try {
    const Json j{{"format", kFormat},
                 {"version", 1},
                 {"document", document.path()},
                 {"base_dir", absolutePath(document.scene().base_dir)},
                 {"saved_at", localTimeText("%Y-%m-%d %H:%M:%S")},
                 {"preset", preset}};
    writeFileAtomically(file_, [&](std::ostream& out) { out << toJsonText(j, 2) << "\n"; });
    lastText_ = text;
    error_.clear();
    return true;
  } catch (const std::exception& e) {
    error_ = std::string("autosave failed: ") + e.what();
    return false;
  }
}

void RecoverySession::finish() {
  if (lock_ < 0) return;
  ::unlink(file_.c_str());
  lastText_.clear();
  finished_ = true;
}

Scene parseRecoveredScene(const RecoveredScene& recovered) {
  return parsePreset(recovered.presetText, recovered.file, recovered.baseDir);
}

}  // namespace glow
