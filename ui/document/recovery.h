#pragma once
// Autosave and crash recovery (issues 16 and 19: "an editor that loses nothing"). While the
// document has unsaved changes, the editor writes it to its own recovery file, on a timer and
// before risky work (opening another preset, adding a mesh, an export). A clean exit removes the
// file; a session that ends any other way (a crash, kill -9, a power cut) leaves it, and the next
// start offers to restore it.
//
// Each running editor holds an advisory lock (flock) on "<pid>.lock" beside its "<pid>.json" in
// $XDG_STATE_HOME/glow/recovery (default ~/.local/state/glow/recovery): a recovery file whose lock
// is free belongs to a session that is gone. Files are written atomically (io/atomic_file.h), so a
// kill during an autosave leaves the previous autosave.
#include <optional>
#include <string>
#include <vector>

#include "document/scene_document.h"

namespace glow {

// A recovered session: its scene as preset text, where it was saved (empty: never), when.
struct RecoveredScene {
  std::string file;          // the recovery file
  std::string documentPath;  // the preset the session was editing ("" for an untitled scene)
  std::string baseDir;       // absolute folder its relative paths resolve against
  std::string savedAt;       // local time of the autosave, for the prompt
  std::string presetText;
};

class RecoverySession {
 public:
  // Creates the folder and takes this process's lock; a folder that cannot be used disables
  // autosave (error() says why) but never stops the editor.
  explicit RecoverySession(std::string folder = defaultFolder());
  ~RecoverySession();
  RecoverySession(const RecoverySession&) = delete;
  RecoverySession& operator=(const RecoverySession&) = delete;

  static std::string defaultFolder();

  // Recovery files of sessions that ended without a clean exit, newest first. Unreadable ones
  // are left out.
  std::vector<RecoveredScene> leftOver() const;
  // Removes a left-over recovery file (after it was restored or declined).
  void discard(const RecoveredScene& scene) const;

  // Writes the document now if it differs from the last autosave (and from its saved state); a
  // document with nothing unsaved removes the recovery file instead. Returns false and sets
  // error() when the write fails; the editor carries on.
  bool autosave(const SceneDocument& document);
  // The clean exit: this session's recovery file is removed.
  void finish();

  const std::string& path() const { return file_; }
  const std::string& error() const { return error_; }

 private:
  std::string folder_, file_, lockFile_;
  int lock_ = -1;
  bool finished_ = false;
  std::string lastText_;
  std::string error_;
};

// The recovered scene as a Scene (meshes are loaded by the live session, like any edit).
Scene parseRecoveredScene(const RecoveredScene& recovered);

}  // namespace glow
