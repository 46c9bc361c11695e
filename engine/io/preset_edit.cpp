#include "io/preset_edit.h"

#include <algorithm>
#include <cctype>

namespace glow {

namespace {

// RFC 6901 reference tokens: "/a/b~1c" -> {"a", "b/c"}.
std::vector<std::string> pointerTokens(const std::string& pointer, const std::string& label) {
  if (pointer.empty() || pointer[0] != '/')
    throw GlowError(label + ": \"" + pointer +
                    "\" is not a JSON pointer: it starts with '/' and names keys and array indices, "
                    "e.g. /discharge/alpha0 or /meshes/1/material/roughness");
  std::vector<std::string> tokens;
  std::string token;
  for (size_t i = 1; i <= pointer.size(); ++i) {
    if (i == pointer.size() || pointer[i] == '/') {
      tokens.push_back(token);
      token.clear();
    } else if (pointer[i] == '~') {
      const char next = i + 1 < pointer.size() ? pointer[i + 1] : '\0';
      if (next != '0' && next != '1')
        throw GlowError(label + ": \"" + pointer + "\": '~' must be followed by 0 (for ~) or 1 (for /)");
      token += next == '0' ? '~' : '/';
      ++i;
    } else {
      token += pointer[i];
    }
  }
  return tokens;
}

bool isArrayIndex(const std::string& token) {
  if (token.empty() || (token.size() > 1 && token[0] == '0')) return false;
  for (char c : token)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return token.size() < 10;
}

const char* typeName(const Json& v) {
  if (v.is_object()) return "an object";
  if (v.is_array()) return "an array";
  if (v.is_string()) return "a string";
  if (v.is_boolean()) return "a boolean";
  if (v.is_number()) return "a number";
  return "null";
}

// The value `pointer` names in `root`, creating missing object keys on the way.
Json& slotFor(Json& root, const std::string& pointer, const std::string& label) {
  const std::vector<std::string> tokens = pointerTokens(pointer, label);
  Json* at = &root;
  std::string walked;
  for (const std::string& token : tokens) {
    if (at->is_array()) {
      if (!isArrayIndex(token))
        throw GlowError(label + ": " + (walked.empty() ? "/" : walked) + " is an array: \"" + token +
                        "\" is not an index (0, 1, ...)");
      const size_t index = std::stoul(token);
      if (index >= at->size())
        throw GlowError(label + ": " + walked + " has " + std::to_string(at->size()) + " elements, so there is no " +
                        walked + "/" + token + " (indices 0 to " + std::to_string(at->size()) + " - 1)");
      at = &(*at)[index];
    } else if (at->is_object()) {
      at = &(*at)[token];  // created as null when absent: the load decides whether it may exist
    } else if (at->is_null()) {
      *at = Json::object();
      at = &(*at)[token];
    } else {
      throw GlowError(label + ": " + walked + " is " + typeName(*at) + ", which has no \"" + token + "\"");
    }
    walked += "/" + token;
  }
  return *at;
}

}  // namespace

std::string PresetEdit::text() const {
  // A string bare when it reads back as itself (rk4), quoted when it would not ("30", "[x").
  if (value.is_string()) {
    const std::string bare = value.get<std::string>();
    try {
      if (parseEditValue(bare, "") == value) return pointer + "=" + bare;
    } catch (const GlowError&) {
    }
  }
  return pointer + "=" + value.dump();
}

Json parseEditValue(const std::string& text, const std::string& where) {
  const size_t first = text.find_first_not_of(" \t");
  if (first == std::string::npos) throw GlowError(where + ": the value is empty");
  const char c = text[first];
  // Text that opens like a JSON array, object or string must be valid JSON: a typo there is an
  // error, not silently a string.
  if (c == '[' || c == '{' || c == '"') return parseJsonText(text, JsonSource{where});
  try {
    return Json::parse(text);
  } catch (const Json::out_of_range&) {
    return parseJsonText(text, JsonSource{where});  // 1e999: the load's "every number must be finite"
  } catch (const Json::exception&) {
    const size_t last = text.find_last_not_of(" \t");
    return Json(text.substr(first, last - first + 1));
  }
}

PresetEdit parsePresetEdit(const std::string& assignment) {
  const size_t eq = assignment.find('=');
  const std::string label = "--set " + assignment;
  if (eq == std::string::npos)
    throw GlowError(label + ": expected POINTER=VALUE, e.g. --set /discharge/alpha0=30");
  PresetEdit edit;
  edit.pointer = assignment.substr(0, eq);
  pointerTokens(edit.pointer, label);  // a malformed pointer is named before anything is loaded
  edit.value = parseEditValue(assignment.substr(eq + 1), label);
  return edit;
}

const Json* presetValueAt(const Json& preset, const std::string& pointer) {
  try {
    const Json::json_pointer p(pointer);
    return preset.contains(p) ? &preset.at(p) : nullptr;
  } catch (const Json::exception&) {
    return nullptr;
  }
}

Scene applyPresetEdit(const Scene& scene, const PresetEdit& edit, const std::string& label) {
  Json preset = presetToJson(scene);
  slotFor(preset, edit.pointer, label) = edit.value;
  return parsePreset(preset.dump(), label, scene.base_dir);
}

Scene applyPresetEdits(const Scene& scene, std::span<const PresetEdit> edits) {
  Scene edited = scene;
  for (const PresetEdit& e : edits) edited = applyPresetEdit(edited, e, "--set " + e.text());
  return edited;
}

namespace {

std::string escapeToken(const std::string& key) {
  std::string out;
  for (char c : key) out += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
  return out;
}

void collectDifferences(const Json& from, const Json& to, const std::string& pointer, std::vector<PresetEdit>& out) {
  if (from == to) return;
  if (from.is_object() && to.is_object()) {
    for (auto it = from.begin(); it != from.end(); ++it)
      if (!to.contains(it.key())) {  // a removed key: only the whole object can say so
        out.push_back({pointer, to});
        return;
      }
    for (auto it = to.begin(); it != to.end(); ++it) {
      const std::string child = pointer + "/" + escapeToken(it.key());
      if (from.contains(it.key())) collectDifferences(from.at(it.key()), it.value(), child, out);
      else out.push_back({child, it.value()});
    }
    return;
  }
  const auto ofObjects = [](const Json& a) {
    return a.is_array() && !a.empty() && std::all_of(a.begin(), a.end(), [](const Json& v) { return v.is_object(); });
  };
  if (from.is_array() && to.is_array() && from.size() == to.size() && ofObjects(from) && ofObjects(to)) {
    for (size_t i = 0; i < to.size(); ++i) collectDifferences(from[i], to[i], pointer + "/" + std::to_string(i), out);
    return;
  }
  out.push_back({pointer, to});
}

}  // namespace

std::vector<PresetEdit> presetDifferences(const Json& from, const Json& to) {
  std::vector<PresetEdit> out;
  if (from == to) return out;
  if (!from.is_object() || !to.is_object()) throw GlowError("presetDifferences: presets are JSON objects");
  collectDifferences(from, to, "", out);
  return out;
}

LoadedScene loadScene(const std::string& presetPath, std::span<const PresetEdit> edits) {
  if (edits.empty()) return loadScene(presetPath);
  LoadedScene loaded;
  loaded.scene = applyPresetEdits(readPresetFile(presetPath), edits);
  for (size_t i = 0; i < loaded.scene.meshes.size(); ++i) {
    try {
      loaded.geometry.meshes.push_back(loadSceneMesh(loaded.scene, i));
    } catch (const GlowError& e) {
      // Name the edit that gave the mesh this source, when one did.
      std::string label = presetPath;
      const std::string mesh = "/meshes/" + std::to_string(i);
      for (const PresetEdit& edit : edits)
        if (edit.pointer == "/meshes" || edit.pointer == mesh || edit.pointer.rfind(mesh + "/source", 0) == 0)
          label = "--set " + edit.text();
      throw GlowError(label + ": " + e.what());
    }
  }
  return loaded;
}

}  // namespace glow
