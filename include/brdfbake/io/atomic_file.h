// SPDX-License-Identifier: MIT
// Files appear whole or not at all: written to a hidden temporary in the target directory, then
// renamed over the target. Within an OutputBatch the renames wait for the batch's commit, so that a
// bake's files appear together or (full disk, read-only file, interrupt) none of them does.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace brdfbake {

/// An output could not be written (unwritable directory, full disk, ...): bad input, exit 2.
struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// A temporary file beside `target`, named ".STEM.brdfbake-tmp.PID.EXT" (hidden, recognisable, with
/// the target's extension so that format detection works). Removed unless commit() renamed it.
class AtomicFile {
 public:
  explicit AtomicFile(std::string target);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::string& temp_path() const { return temp_; }
  const std::string& target() const { return target_; }
  /// Renames the temporary over the target (or hands it to the current OutputBatch, which does
  /// so in its commit()); throws OutputError on failure, and for a read-only target.
  void commit();

 private:
  std::string target_;
  std::string temp_;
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

  /// Renames every file handed over; throws OutputError on the first that cannot be.
  void commit();

 private:
  friend class AtomicFile;
  friend std::string current_location(const std::string& target);
  struct Pending {
    std::string temp, target;
  };
  std::vector<Pending> pending_;
  OutputBatch* outer_;
};

/// Where the bytes written for `target` are now: its temporary while the current OutputBatch holds
/// it, else `target` itself.
std::string current_location(const std::string& target);

/// Throws OutputError unless `target` is absent or a regular file this process may replace: an
/// existing read-only file is not silently replaced, though rename() would allow it.
void check_replaceable(const std::string& target);

/// Throws OutputError unless a file can be created in `dir`: found before a long bake, not after.
void check_writable_directory(const std::string& dir);

/// Creates `dir` (and parents) if needed; throws OutputError naming it if that fails.
void ensure_directory(const std::string& dir);

/// Removes the temporaries an earlier bake left in `dir` when it was killed (SIGKILL cannot be
/// caught): hidden files named ".STEM.brdfbake-tmp.PID.EXT" whose process has ended (a bake
/// running into the same directory keeps its own). Returns how many it removed.
int remove_stale_temporaries(const std::string& dir);

/// Writes `text` to `path` atomically.
void write_text_file(const std::string& path, const std::string& text);

}  // namespace brdfbake
