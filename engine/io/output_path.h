#pragma once
// Where glow may write (issue 14's output rules, docs/cli.md "Outputs"). An output is a new name
// or an existing regular file, nothing else: the atomic save renames its temporary file over the
// name, which would replace a symlink such as /dev/stdout, and a device, a pipe or a directory is
// not a file a user means to lose. The format follows the name's extension, and a command checks
// its outputs before the work starts, so a bad name or an unwritable folder costs no render.
#include <initializer_list>
#include <string>

namespace glow {

// Throws a GlowError naming `path` unless it may be an output: not "-" (glow writes files, not
// standard output), ending in one of `extensions` when any are given (".exr"; case-insensitive),
// a new name or a regular file (never a symlink, device, pipe, socket or directory), in a folder
// that exists and takes a new file (tried: a temporary file is created there and removed).
void requireOutputPath(const std::string& path, std::initializer_list<const char*> extensions = {});

// The type rule alone, at the moment of the rename (io/atomic_file.h): a new name or a regular
// file. Throws a GlowError naming `path` and what it is.
void requireReplaceable(const std::string& path);

// The extension of `path` in lower case, with its dot (".exr"); empty when it has none.
std::string lowerExtension(const std::string& path);

}  // namespace glow
