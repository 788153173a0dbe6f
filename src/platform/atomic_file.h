// SPDX-License-Identifier: MIT
// Files appear whole or not at all: written to a hidden temporary in the target directory, then
// renamed over the target. Within an OutputBatch the renames wait for the batch's commit, so that a
// bake's files appear together or (full disk, read-only file, interrupt) none of them does.
// Temporaries are created exclusively under an unpredictable name and never through a link, and
// written through their own descriptor: a link planted in the directory cannot redirect a write.
#pragma once

#include <sys/types.h>

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "brdfbake/errors.h"

namespace brdfbake {

/// An output could not be written (unwritable directory, full disk, ...): bad input, exit 2.
struct OutputError : UserError {
  using UserError::UserError;
};

/// Whether a directory entry's `name` is one of brdfbake's temporaries,
/// ".STEM.brdfbake-tmp.XXXXXXXXXXXXXXXX[.EXT]" with 16 lowercase hex digits: exactly that pattern.
bool is_temporary_name(const std::string& name);

/// A temporary file beside `target`, named ".STEM.brdfbake-tmp.XXXXXXXXXXXXXXXX.EXT" (hidden,
/// recognisable, 64 random bits, with the target's extension). Created at construction with
/// O_CREAT | O_EXCL | O_NOFOLLOW (mode 0644 less the umask); removed unless commit() renamed it.
class AtomicFile {
 public:
  explicit AtomicFile(std::string target);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::string& temp_path() const { return temp_; }
  const std::string& target() const { return target_; }
  /// The temporary's descriptor, open for writing until commit().
  int fd() const { return fd_; }
  /// Writes all `n` bytes at the descriptor's position; throws OutputError naming the target.
  void write(const void* data, size_t n);
  /// Flushes the temporary to disk (fsync) and renames it over the target, or starts its writeback
  /// and hands it to the current OutputBatch, whose commit() flushes and renames; throws
  /// OutputError on failure, and for a read-only target or one that is a link.
  void commit();

 private:
  std::string target_;
  std::string temp_;
  int fd_ = -1;
  bool committed_ = false;
};

/// While alive, the AtomicFiles committed on this thread are renamed into place only by commit():
/// all of them, in order. Destroyed uncommitted (an error or an interrupt), it removes their
/// temporaries and every target stays as it was.
class OutputBatch {
 public:
  OutputBatch();
  ~OutputBatch();
  OutputBatch(const OutputBatch&) = delete;
  OutputBatch& operator=(const OutputBatch&) = delete;

  /// Checks every target and temporary first and flushes every temporary to disk (fsync), then
  /// renames every file handed over and syncs their directories; throws OutputError if a file
  /// cannot be flushed or renamed (before the first rename, nothing has changed).
  void commit();

  /// A temporary handed over, with the identity (device, inode) it had when it was written.
  struct Pending {
    std::string temp, target;
    dev_t device;
    ino_t inode;
  };

 private:
  friend class AtomicFile;
  friend std::string current_location(const std::string& target);
  std::vector<Pending> pending_;
  OutputBatch* outer_;
};

/// Where the bytes written for `target` are now: its temporary while the current OutputBatch holds
/// it, else `target` itself.
std::string current_location(const std::string& target);

/// Throws OutputError unless `target` is absent or a regular file this process may replace: an
/// existing read-only file is not silently replaced, though rename() would allow it; a link is
/// refused; so is a name too long for the directory (with its temporary's suffix).
void check_replaceable(const std::string& target);

/// Throws OutputError unless a file can be created in `dir`: found before a long bake, not after.
void check_writable_directory(const std::string& dir);

/// Creates `dir` (and parents) if needed; throws OutputError naming it if that fails.
void ensure_directory(const std::string& dir);

/// Removes the temporaries an earlier bake left in `dir` when it was killed (SIGKILL cannot be
/// caught): every entry whose name is_temporary_name(). Only for a caller holding the directory's
/// lock (output_dir.h): then no other bake is writing there. Returns how many it removed.
int remove_stale_temporaries(const std::string& dir);

/// Writes `text` to `path` atomically.
void write_text_file(const std::string& path, const std::string& text);

}  // namespace brdfbake
