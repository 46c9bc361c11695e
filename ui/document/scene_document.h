#pragma once
// The open preset as the editor holds it: the Scene, where it lives on disk, whether it has
// unsaved changes, and the undo history. Scenes are plain values, so undo keeps whole copies: a
// preset is kilobytes, and nothing can go out of sync with a list of inverse operations.
//
// Every state of the scene has a revision number: a new one for every edit, the old one back on
// undo and redo. The editor hands the scene to the renderer when the revision changes, and the
// document is dirty when its revision is not the one last saved, so nothing is ever serialised
// (or compared field by field, but once per gesture) to find out whether something changed.
#include <cstdint>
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
  uint64_t revision() const { return revision_; }
  bool dirty() const { return revision_ != savedRevision_; }

  // An edit in progress (a slider being dragged) changes the scene at once but becomes one undo
  // step: edit() replaces the scene (remembering the one before the gesture), commitEdit() ends
  // the gesture and records the step if the scene differs from the one before it; a gesture that
  // ends where it began (a drag returned to its start, an Esc) gets its old revision back.
  void edit(const Scene& edited);
  void commitEdit();
  bool editing() const { return before_.has_value(); }
  void apply(const Scene& edited);  // a whole discrete edit: edit() and commitEdit()

  bool canUndo() const { return !undo_.empty(); }
  bool canRedo() const { return !redo_.empty(); }
  void undo();
  void redo();

  // Replaces the scene (after "open" or "new"): history cleared, saved state = this scene, or
  // with `saved` false a scene that was never saved (dirty until it is).
  void reset(Scene scene, std::string path, bool saved = true);
  // After a crash recovery (document/recovery.h): the restored scene, to be saved to `path`
  // ("" if it never was); history cleared, and unsaved until it is saved.
  void resetUnsaved(Scene scene, std::string path);
  // After a successful save to `path`: the saved scene (its paths rebased) becomes current.
  void markSaved(Scene saved, std::string path);

 private:
  struct State {
    Scene scene;
    uint64_t revision = 0;
  };
  uint64_t nextRevision() { return ++lastRevision_; }

  Scene scene_;
  std::string path_;
  uint64_t revision_ = 0;
  uint64_t savedRevision_ = 0;
  uint64_t lastRevision_ = 0;
  std::optional<State> before_;  // the state when the gesture began
  std::vector<State> undo_, redo_;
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
