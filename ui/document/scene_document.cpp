#include "document/scene_document.h"

#include <cstdlib>
#include <filesystem>

#include "io/atomic_file.h"

namespace glow {

SceneDocument::SceneDocument(Scene scene, std::string path) { reset(std::move(scene), std::move(path)); }

void SceneDocument::edit(const Scene& edited) {
  if (!before_) before_ = State{scene_, revision_};
  scene_ = edited;
  revision_ = nextRevision();
}

void SceneDocument::commitEdit() {
  if (!before_) return;
  if (before_->scene == scene_) {
    revision_ = before_->revision;  // nothing changed after all
  } else {
    undo_.push_back(std::move(*before_));
    if (undo_.size() > kMaxHistory) undo_.erase(undo_.begin());
    redo_.clear();
  }
  before_.reset();
}

void SceneDocument::apply(const Scene& edited) {
  commitEdit();
  edit(edited);
  commitEdit();
}

void SceneDocument::undo() {
  commitEdit();
  if (undo_.empty()) return;
  redo_.push_back({std::move(scene_), revision_});
  scene_ = std::move(undo_.back().scene);
  revision_ = undo_.back().revision;
  undo_.pop_back();
}

void SceneDocument::redo() {
  commitEdit();
  if (redo_.empty()) return;
  undo_.push_back({std::move(scene_), revision_});
  scene_ = std::move(redo_.back().scene);
  revision_ = redo_.back().revision;
  redo_.pop_back();
}

void SceneDocument::reset(Scene scene, std::string path, bool saved) {
  scene_ = std::move(scene);
  path_ = std::move(path);
  revision_ = nextRevision();
  savedRevision_ = saved ? revision_ : 0;
  before_.reset();
  undo_.clear();
  redo_.clear();
}

void SceneDocument::resetUnsaved(Scene scene, std::string path) { reset(std::move(scene), std::move(path), false); }

void SceneDocument::markSaved(Scene saved, std::string path) {
  // Saving rebases relative paths, which is a new state of the scene only when they moved.
  if (!(saved == scene_)) {
    scene_ = std::move(saved);
    revision_ = nextRevision();
  }
  path_ = std::move(path);
  savedRevision_ = revision_;
}

// ---- RecentFiles ---------------------------------------------------------------------------

namespace {

std::string recentPath() {
  const char* xdg = std::getenv("XDG_CONFIG_HOME");
  const char* home = std::getenv("HOME");
  const std::filesystem::path base = xdg && *xdg ? xdg : (home ? std::filesystem::path(home) / ".config" : ".");
  return (base / "glow" / "recent.json").string();
}

constexpr size_t kMaxRecent = 10;

}  // namespace

RecentFiles RecentFiles::load() {
  RecentFiles r;
  try {
    const auto j = nlohmann::json::parse(readTextFile(recentPath()));
    for (const auto& p : j.value("presets", nlohmann::json::array())) r.presets_.push_back(p.get<std::string>());
    for (const auto& p : j.value("meshes", nlohmann::json::array())) r.meshes_.push_back(p.get<std::string>());
  } catch (const std::exception&) {
    // No list yet, or an unreadable one: start empty (it is only a convenience).
  }
  return r;
}

void RecentFiles::add(const std::string& kind, const std::string& path) {
  auto& list = kind == "meshes" ? meshes_ : presets_;
  std::error_code ec;
  const std::string absolute = std::filesystem::absolute(path, ec).lexically_normal().string();
  if (ec) return;  // a convenience list: a path that cannot be made absolute is not remembered
  std::erase(list, absolute);
  list.insert(list.begin(), absolute);
  if (list.size() > kMaxRecent) list.resize(kMaxRecent);
}

const std::vector<std::string>& RecentFiles::list(const std::string& kind) const {
  return kind == "meshes" ? meshes_ : presets_;
}

void RecentFiles::save() const {
  try {
    const std::string path = recentPath();
    std::error_code ec;
    std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ec);
    const nlohmann::json j{{"presets", presets_}, {"meshes", meshes_}};
    writeFileAtomically(path, [&](std::ostream& out) { out << toJsonText(j, 2) << "\n"; });
  } catch (const std::exception&) {
    // Not being able to remember recent files must never stop the editor.
  }
}

}  // namespace glow
