#pragma once
// One edit of a preset through a JSON pointer (RFC 6901), e.g. /discharge/alpha0 = 30. The
// command line's `--set`, the editor script's `set`, the editor's wedge and snapshots, every
// wedge point and the Python module's Scene.set all go through applyPresetEdit, and the edited
// preset is re-read exactly as a load reads a file (io/preset.h): the same errors, naming the
// JSON path and the allowed range, after a label that names the edit ("--set /x=1: $.x: ...").
#include <span>
#include <string>
#include <vector>

#include "core/json_reader.h"
#include "io/preset.h"

namespace glow {

struct PresetEdit {
  std::string pointer;  // "/discharge/alpha0"
  Json value;
  // "/discharge/alpha0=30": the form --set takes, and how wedge.json and labels name an edit.
  std::string text() const;
  bool operator==(const PresetEdit&) const = default;
};

// The value of an edit from its text: JSON when the text reads as JSON (30, 1e-3, [0, 1, 2],
// "neon", true, {"alpha0": 3}), a bare word otherwise (euler is the string "euler"), so enum
// values need no shell quoting. Text that starts like JSON but is not valid JSON is an error
// naming `where` and the column.
Json parseEditValue(const std::string& text, const std::string& where);

// "POINTER=VALUE", what --set takes. Throws GlowError for a missing '=' or an empty pointer.
PresetEdit parsePresetEdit(const std::string& assignment);

// The scene with the edit applied, re-read as a load reads a file; `label` starts every error
// (e.g. "--set /discharge/alpha0=-1" or "script.txt:12"). Object keys on the way that do not
// exist yet are created (the load then says whether they are allowed, listing the keys that
// are); array indices must exist. The scene keeps its base_dir. Meshes are not loaded here.
Scene applyPresetEdit(const Scene& scene, const PresetEdit& edit, const std::string& label);

// Each edit in turn, each one validated on its own and labelled "--set POINTER=VALUE".
Scene applyPresetEdits(const Scene& scene, std::span<const PresetEdit> edits);

// The value a preset has at `pointer` (nullptr when there is none).
const Json* presetValueAt(const Json& preset, const std::string& pointer);

// The edits that turn preset `from` into preset `to`, applied in order by applyPresetEdits: one
// per changed leaf (a number, string or boolean), one per changed array of numbers ([x, y, z] as
// a whole), objects and arrays of objects compared key by key and index by index; where keys are
// removed or an array of objects changes length, the enclosing value as a whole. Empty when the
// two are equal. (What the editor writes as --set edits of unsaved changes, and how it labels a
// snapshot by what changed.)
std::vector<PresetEdit> presetDifferences(const Json& from, const Json& to);

// readPresetFile, the edits, then the meshes of the edited scene (loadScene with edits).
LoadedScene loadScene(const std::string& presetPath, std::span<const PresetEdit> edits);

}  // namespace glow
