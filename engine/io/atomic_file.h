#pragma once
// Atomic saves (the brief: "saves are atomic, nothing is lost"): the content goes to a temporary
// file beside the target, is flushed to disk, and is renamed over the target only when complete.
#include <functional>
#include <ostream>
#include <string>

namespace glow {

// Calls `write` with a stream on a temporary file, then renames it to `path`. On any failure the
// temporary file is removed, `path` is untouched, and a GlowError names the path and the cause.
// `path` must be a new name or a regular file (io/output_path.h's rule, checked before the rename).
void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write);

// Renames a finished temporary file over `path` (the last step of writeFileAtomically, shared by
// writers that produce the temporary file themselves, like the EXR writer).
void commitTemporaryFile(const std::string& tempPath, const std::string& path);
std::string temporaryPathFor(const std::string& path);

std::string readTextFile(const std::string& path);  // GlowError when missing or unreadable

}  // namespace glow
