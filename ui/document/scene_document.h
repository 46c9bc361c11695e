#pragma once
// The open preset as the editor holds it: the Scene, where it lives on disk, whether it has
// unsaved changes, and the undo history. Scenes are plain values, so undo keeps whole copies: a
// preset is kilobytes, and nothing can go out of sync with a list of inverse operations.
#include <optional>
#include <string>
#include <vector>

#include "scene/scene.h"

namespace glow {

class SceneDocument {
 public:
  SceneDocument() = default;
  SceneDocument(Scene scene, std::string path);

  const Scene& scene() const { return scene_; }
  const std::string& path() const { return path_; }  // empty: never saved
  bool dirty() const;

  // An edit in progress (a slider being dragged) changes the scene at once but becomes one undo
  // step: beginEdit() remembers the scene before it, commitEdit() records the step if anything
  // changed. apply() is a whole discrete edit.
  Scene& beginEdit();
  void commitEdit();
  bool editing() const { return before_.has_value(); }
  void apply(const Scene& edited);

  bool canUndo() const { return !undo_.empty(); }
  bool canRedo() const { return !redo_.empty(); }
  void undo();
  void redo();

  // Replaces the scene (after "open"): history cleared, saved state = this scene.
  void reset(Scene scene, std::string path);
  // After a crash recovery (document/recovery.h): the restored scene, to be saved to `path`
  // ("" if it never was); history cleared, and unsaved until it is saved.
  void resetUnsaved(Scene scene, std::string path);
  // After a successful save to `path`: the saved scene (its paths rebased) becomes current.
  void markSaved(Scene saved, std::string path);

 private:
  Scene scene_;
  std::string path_;
  std::string savedJson_;  // the preset text last saved or opened: dirty = differs from it
  std::optional<Scene> before_;
  std::vector<Scene> undo_, redo_;
  static constexpr size_t kMaxHistory = 500;
};

// Most-recently-used preset and mesh paths, kept in ~/.config/glow/recent.json.
class RecentFiles {
 public:
  static RecentFiles load();
  void add(const std::string& kind, const std::string& path);  // kind: "presets" or "meshes"
  const std::vector<std::string>& list(const std::string& kind) const;
  void save() const;

 private:
  std::vector<std::string> presets_, meshes_;
};

}  // namespace glow
