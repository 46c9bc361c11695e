#pragma once
// Atomic saves (the brief: "saves are atomic, nothing is lost"): the content goes to a temporary
// file beside the target, is flushed to disk, and is renamed over the target only when complete.
//
// The output rules, the one place every writer and every command takes them from (issues 14 and
// 16; docs/cli.md "Outputs"):
//   - what an output may replace: a new name, or a regular file, also through a symbolic link
//     (the link's target is replaced, the link stays). "-" (standard output), a directory, a
//     device such as /dev/null, a FIFO, a socket, a dangling link and a link into /dev, /proc or
//     /sys (/dev/stdout) are refused before anything is written, and again at the rename, since
//     what is at the name may change during an hour's render (rename(2) would replace a link or a
//     device node itself);
//   - the format comes from the name's extension (outputFormat), never EXR data under a .png name;
//   - a command checks its outputs before its work (checkOutputWritable), so a bad name or an
//     unwritable folder costs no render.
//
// Temporary files are named ".NAME.tmp<pid>_<n>" and hold an advisory lock (flock) while they are
// written. A process killed mid-write (kill -9, a crash, power loss) leaves its temporary behind
// with the lock gone; the next write to NAME removes every such unlocked ".NAME.tmp*", so
// leftovers never accumulate. A SIGINT or SIGTERM (core/interrupt.h) makes commit() throw
// Interrupted instead of renaming, and the temporary is removed as the exception unwinds.
#include <functional>
#include <initializer_list>
#include <ostream>
#include <string>

namespace glow {

// Checks that `path` may be written (the rules above) and returns the file to write: `path`
// itself, or the target of the symbolic link `path`. Throws GlowError "<path>: <reason>".
std::string resolveOutputPath(const std::string& path);

// The format of the output `path`: its extension in lower case (".exr"), which must be one of
// `formats` (compared without case). Otherwise a GlowError "<path>: <option>: the format comes
// from the extension, which must be .exr or .png" (`option`, the command-line option that named
// the file, left out when empty).
std::string outputFormat(const std::string& path, std::initializer_list<const char*> formats,
                         const std::string& option = "");

// Checks, before hours of rendering, that `path` may be written (resolveOutputPath), then that
// its extension is one of `formats` when any are given (outputFormat), then that its folder takes
// a new file (creates and removes a temporary there): a read-only or missing folder is reported
// now. Every command calls it for every output before its work.
void checkOutputWritable(const std::string& path, std::initializer_list<const char*> formats = {},
                         const std::string& option = "");

// A temporary file beside an output, renamed over it by commit(), removed if never committed.
class TemporaryFile {
 public:
  explicit TemporaryFile(const std::string& outputPath);
  ~TemporaryFile();
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;

  const std::string& path() const { return temp_; }
  const std::string& target() const { return target_; }  // the file commit() replaces
  const std::string& output() const { return output_; }  // as the user named it, for messages
  // Appends bytes, all or a GlowError naming the output and the system's reason (a full disk, a
  // file-size limit); between chunks of 1 MiB, Interrupted when a signal arrived. Every writer
  // goes through here, so no library's unchecked write can leave a cut file under the name.
  void write(const void* data, size_t size);
  // fsync, then rename over the target (keeping the replaced file's permissions), then fsync
  // the folder. Throws Interrupted when a signal arrived, GlowError when the target is no longer
  // a new name or a regular file (then the temporary is removed and nothing replaced) or when the
  // rename fails.
  void commit();
  // Removes the temporary now (what the destructor does when commit() was never reached).
  void discard();

 private:
  std::string output_, target_, temp_;
  int fd_ = -1;  // holds the lock until commit or discard
  bool done_ = false;
};

// Calls `write` with a stream on a temporary file, then renames it to `path`. On any failure the
// temporary file is removed, `path` is untouched, and a GlowError names the path and the cause.
void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write);

// Copies the file `from` to `to` the same way: `to` is the whole copy or untouched.
void copyFileAtomically(const std::string& from, const std::string& to);

// Removes the unlocked ".NAME.tmp*" files that killed writers left beside `path`; returns how
// many. Every TemporaryFile does this first; exposed for tests.
int removeStaleTemporaries(const std::string& path);

std::string readTextFile(const std::string& path);  // GlowError when missing or unreadable

}  // namespace glow
