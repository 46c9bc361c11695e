#pragma once
// The one place where Glow touches a path a user gave it (issue 16): every filesystem call on
// such a path is made here, checked, and reported as "<path>: <reason>" in a GlowError (the
// executables print it as "glow: error: ..."). Nothing here throws std::filesystem_error, and a
// symlink loop, a name longer than NAME_MAX, a directory, a device or a FIFO is an error like a
// missing file. Only regular files are read, and only up to a stated size.
#include <cstdint>
#include <string>
#include <vector>

namespace glow {

// Size bounds of what is read (docs/preset.md "Files and limits").
inline constexpr uint64_t kMaxPresetBytes = uint64_t(64) << 20;   // 64 MiB
inline constexpr uint64_t kMaxMeshBytes = uint64_t(1) << 30;      // 1 GiB
inline constexpr uint64_t kMaxScriptBytes = uint64_t(16) << 20;   // 16 MiB

// The path as it appears in messages: bytes that are not UTF-8 written as \xNN (core/utf8.h).
std::string displayPath(const std::string& path);
[[noreturn]] void failPath(const std::string& path, const std::string& reason);

enum class PathKind { Missing, RegularFile, Directory, Other };

// What `path` is, following symbolic links. A path that cannot be looked at (a loop, a name too
// long, a folder without search permission) is a GlowError, not "missing".
PathKind pathKind(const std::string& path);
// The same as a description: "a directory", "a character device", "a FIFO", ...
std::string describeKind(const std::string& path);

// The whole content of the regular file `path`, at most `maxBytes` long. `what` names the file in
// the message ("mesh file", "preset"): "x.obj: mesh file not found", "/dev/zero: the mesh file is
// not a regular file (a character device)", "big.ply: the mesh file is 3.1 GiB; the limit is 1 GiB".
std::string readRegularFile(const std::string& path, uint64_t maxBytes, const std::string& what);

// `path` made absolute against the working directory (lexically normalised, links kept).
std::string absolutePath(const std::string& path);

// The extension of `path` in lower case, with its dot (".exr"); empty when it has none. What a
// file's format is decided by, for readers (mesh files) and writers (io/atomic_file.h's outputs).
std::string lowerExtension(const std::string& path);

// The entries of a folder for a file browser: never throws; unreadable entries are left out.
struct DirectoryEntry {
  std::string name;
  bool directory = false;
};
std::vector<DirectoryEntry> listDirectory(const std::string& folder);

}  // namespace glow
