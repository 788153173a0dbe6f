// SPDX-License-Identifier: MIT
#include "platform/atomic_file.h"

#include <fcntl.h>
#include <limits.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <set>
#include <string_view>

namespace fs = std::filesystem;

namespace brdfbake {

namespace {

constexpr int suffix_digits = 16;  // 64 random bits: a name no one can plant a link at in advance

/// The directory holding `path` ("." for a bare name).
std::string parent_of(const std::string& path) {
  const std::string p = fs::path(path).parent_path().string();
  return p.empty() ? "." : p;
}

/// ".STEM.brdfbake-tmp.SUFFIX.EXT" beside `target`: hidden, recognisable, with the target's
/// extension so that format detection works.
std::string temporary_path(const std::string& target, const std::string& suffix) {
  const fs::path p(target);
  return (p.parent_path() / ("." + p.stem().string() + ".brdfbake-tmp." + suffix + p.extension().string())).string();
}

/// 16 lowercase hex digits from the kernel's random source.
std::string random_suffix() {
  unsigned char bytes[suffix_digits / 2];
  if (getrandom(bytes, sizeof bytes, 0) != static_cast<ssize_t>(sizeof bytes)) {
    throw OutputError(std::string("cannot make a temporary file name: getrandom: ") + std::strerror(errno));
  }
  std::string s;
  for (unsigned char b : bytes) s += "0123456789abcdef"[b >> 4], s += "0123456789abcdef"[b & 15];
  return s;
}

/// Creates a fresh temporary beside `target` and returns its descriptor (or -1 with errno set);
/// `temp` receives its path. Never opens an existing file and never follows a link: a name that
/// exists (a planted link, a clash) is skipped for another random one.
int create_temporary(const std::string& target, std::string& temp) {
  for (int attempt = 0; attempt < 16; ++attempt) {
    temp = temporary_path(target, random_suffix());
    const int fd = open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd >= 0 || errno != EEXIST) return fd;
  }
  return -1;  // errno is EEXIST
}

/// Why a file cannot be created in `dir`, in words.
std::string creation_problem(const std::string& dir, int error) {
  struct stat st {};
  if (error == ENOENT && stat(dir.c_str(), &st) != 0) return "the directory " + dir + " no longer exists (removed during the bake?)";
  return std::strerror(error);
}

thread_local OutputBatch* current_batch = nullptr;

/// Whether `st` is the temporary `p` as it was written: not replaced by another file, or by a
/// link, since.
bool is_written_temporary(const struct stat& st, const OutputBatch::Pending& p) {
  return S_ISREG(st.st_mode) && st.st_dev == p.device && st.st_ino == p.inode;
}

OutputError temporary_replaced(const OutputBatch::Pending& p) {
  return OutputError("cannot write " + p.target + ": its temporary " + p.temp + " was replaced or removed during the bake");
}

/// Renames `p`'s temporary over its target, if the temporary is still the file that was written
/// and the target may be replaced.
void rename_into_place(const OutputBatch::Pending& p) {
  struct stat st {};
  if (lstat(p.temp.c_str(), &st) != 0 || !is_written_temporary(st, p)) throw temporary_replaced(p);
  check_replaceable(p.target);
  if (std::rename(p.temp.c_str(), p.target.c_str()) != 0) {
    throw OutputError("cannot write " + p.target + ": " + std::strerror(errno));
  }
}

/// fsync(fd), again if a signal interrupted it (SIGINT and SIGTERM are caught without SA_RESTART).
bool synced(int fd) {
  while (fsync(fd) != 0) {
    if (errno != EINTR) return false;
  }
  return true;
}

/// Starts writing the temporary's data to disk without waiting: the fsync in the batch's commit then
/// finds most of it written, and one journal commit can serve every file of the batch. Only a hint:
/// a file system that cannot (EINVAL, ESPIPE) leaves it all to the fsync.
void start_writeback(int fd) {
  sync_file_range(fd, 0, 0, SYNC_FILE_RANGE_WRITE);
}

/// fsync()s a batch's temporary, opened again without following a link and checked to be the
/// file that was written; throws OutputError if it cannot be (then nothing is renamed).
void sync_temporary(const OutputBatch::Pending& p) {
  // O_NONBLOCK: a FIFO planted in its place must not hang the open (it then fails the check).
  const int fd = open(p.temp.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0 && (errno == ENOENT || errno == ELOOP)) throw temporary_replaced(p);  // removed, or a link now
  if (fd < 0) throw OutputError("cannot write " + p.target + ": " + std::strerror(errno));
  struct stat st {};
  const bool same = fstat(fd, &st) == 0 && is_written_temporary(st, p);
  const bool ok = same && synced(fd);
  const int error = errno;
  close(fd);
  if (!same) throw temporary_replaced(p);
  if (!ok) throw OutputError("cannot write " + p.target + ": " + std::strerror(error));
}

/// Every temporary of a batch on disk before any of them is renamed: a power loss cannot leave an
/// empty file under a target's name.
void sync_temporaries(const std::vector<OutputBatch::Pending>& files) {
  for (const OutputBatch::Pending& p : files) sync_temporary(p);
}

/// Makes the renames in `dir` durable: without it a power loss may keep the old names (or, on some
/// file systems, a new name over an empty file).
void sync_directory(const std::string& dir) {
  const int fd = open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  // EINVAL: a file system that cannot sync directories (the renames are as durable as it makes them).
  const bool ok = fd >= 0 && (synced(fd) || errno == EINVAL);
  const int error = errno;
  if (fd >= 0) close(fd);
  if (!ok) throw OutputError("cannot write into the directory " + dir + ": fsync: " + std::strerror(error));
}

void sync_directories(const std::vector<OutputBatch::Pending>& files) {
  std::set<std::string> dirs;
  for (const OutputBatch::Pending& p : files) dirs.insert(parent_of(p.target));
  for (const std::string& d : dirs) sync_directory(d);
}

/// What a target held before a commit replaced it: nothing, or a file kept under a second name.
struct Previous {
  bool existed = false;
  std::string kept;  ///< a hard link named as a temporary; empty where the file system has none
};

/// Keeps the file `target` names now under a second name, for a failed commit to put back.
Previous keep_previous(const std::string& target) {
  struct stat st {};
  if (lstat(target.c_str(), &st) != 0) return {};  // absent: undone by removing the new file
  for (int attempt = 0; attempt < 16; ++attempt) {
    const std::string kept = temporary_path(target, random_suffix());
    if (link(target.c_str(), kept.c_str()) == 0) return {true, kept};
    if (errno != EEXIST) break;
  }
  return {true, ""};  // no hard links here (EPERM, EOPNOTSUPP, ...): this one cannot be put back
}

/// Undoes the first `count` renames of a commit: each target gets its previous file back, or is
/// removed if it had none; the kept file of the rename that failed is dropped.
void restore_previous(const std::vector<OutputBatch::Pending>& files, const std::vector<Previous>& previous, size_t count) {
  for (size_t j = 0; j < count; ++j) {
    if (!previous[j].existed) std::remove(files[j].target.c_str());
    else if (!previous[j].kept.empty()) std::rename(previous[j].kept.c_str(), files[j].target.c_str());
  }
  if (count < previous.size() && !previous[count].kept.empty()) std::remove(previous[count].kept.c_str());
}

void remove_temporaries(const std::vector<OutputBatch::Pending>& files, size_t from) {
  for (size_t j = from; j < files.size(); ++j) std::remove(files[j].temp.c_str());
}

}  // namespace

// The names temporary_path() makes: "." STEM ".brdfbake-tmp." 16 lower-case hex digits, then an
// extension without dots or none (STEM may itself hold the marker: every occurrence is tried). No
// std::regex: compiling one costs more than the rest of a small bake's start-up.
bool is_temporary_name(const std::string& name) {
  constexpr std::string_view marker = ".brdfbake-tmp.";
  const std::string_view n = name;
  if (n.empty() || n[0] != '.') return false;
  auto hex = [](char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'); };
  for (size_t p = n.find(marker, 1); p != std::string_view::npos; p = n.find(marker, p + 1)) {
    const std::string_view rest = n.substr(p + marker.size());
    if (rest.size() < 16 || !std::all_of(rest.begin(), rest.begin() + 16, hex)) continue;
    const std::string_view extension = rest.substr(16);
    if (extension.empty() || (extension[0] == '.' && extension.find('.', 1) == std::string_view::npos)) return true;
  }
  return false;
}

AtomicFile::AtomicFile(std::string target) : target_(std::move(target)) {
  fd_ = create_temporary(target_, temp_);
  if (fd_ < 0) throw OutputError("cannot write " + target_ + ": " + creation_problem(parent_of(target_), errno));
}

AtomicFile::~AtomicFile() {
  if (fd_ >= 0) close(fd_);
  if (!committed_) std::remove(temp_.c_str());
}

void AtomicFile::write(const void* data, size_t n) {
  const char* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t written = ::write(fd_, p, n);
    if (written < 0 && errno == EINTR) continue;
    if (written <= 0) throw OutputError("cannot write " + target_ + ": " + std::strerror(written < 0 ? errno : ENOSPC));
    p += written, n -= static_cast<size_t>(written);
  }
}

void AtomicFile::commit() {
  struct stat st {};
  // On disk before its name is: a power loss cannot leave an empty file under the target's name.
  // In a batch, the fsync waits for the batch's commit (sync_temporaries), which makes every file
  // durable before the first rename.
  const auto failed = [&] { return OutputError("cannot write " + target_ + ": " + std::strerror(errno)); };
  if (current_batch) start_writeback(fd_);
  else if (!synced(fd_)) throw failed();
  if (fstat(fd_, &st) != 0) throw failed();
  const int closed = close(fd_);
  fd_ = -1;
  if (closed != 0) throw failed();
  const OutputBatch::Pending p{temp_, target_, st.st_dev, st.st_ino};
  if (current_batch) {
    current_batch->pending_.push_back(p);  // synced, checked and renamed by its commit()
  } else {
    rename_into_place(p);
    sync_directories({p});
  }
  committed_ = true;
}

OutputBatch::OutputBatch() : outer_(current_batch) { current_batch = this; }

OutputBatch::~OutputBatch() {
  current_batch = outer_;
  remove_temporaries(pending_, 0);
}

void OutputBatch::commit() {
  current_batch = outer_;
  std::vector<Pending> pending = std::move(pending_);
  pending_.clear();
  // Every target is checked before the first rename, so a read-only or linked target found here
  // leaves all of them as they were.
  try {
    for (const Pending& p : pending) check_replaceable(p.target);
    sync_temporaries(pending);
  } catch (...) {
    remove_temporaries(pending, 0);
    throw;
  }
  // Each file replaced is kept (a hard link) until every rename has succeeded: a rename that fails
  // half-way puts the earlier ones back, so the directory is wholly old or wholly new.
  std::vector<Previous> previous(pending.size());
  for (size_t i = 0; i < pending.size(); ++i) {
    try {
      previous[i] = keep_previous(pending[i].target);
      rename_into_place(pending[i]);
    } catch (...) {
      restore_previous(pending, previous, i);
      remove_temporaries(pending, i);
      throw;
    }
  }
  for (const Previous& p : previous) {
    if (!p.kept.empty()) std::remove(p.kept.c_str());
  }
  sync_directories(pending);
}

std::string current_location(const std::string& target) {
  for (const OutputBatch* b = current_batch; b; b = b->outer_) {
    for (const OutputBatch::Pending& p : b->pending_) {
      if (p.target == target) return p.temp;
    }
  }
  return target;
}

void check_replaceable(const std::string& target) {
  // The temporary's name is the longest the directory must take.
  const std::string temp_name = fs::path(temporary_path(target, std::string(suffix_digits, '0'))).filename().string();
  const long longest = pathconf(parent_of(target).c_str(), _PC_NAME_MAX);
  if (temp_name.size() > static_cast<size_t>(longest > 0 ? longest : NAME_MAX)) {
    throw OutputError("cannot write " + target + ": the name is too long (its temporary's name has " +
                      std::to_string(temp_name.size()) + " bytes, the directory takes at most " +
                      std::to_string(longest > 0 ? longest : NAME_MAX) + ")");
  }
  struct stat st {};
  if (lstat(target.c_str(), &st) != 0) {
    if (errno == ENOENT || errno == ENOTDIR) return;  // absent (its directory too): nothing to replace
    throw OutputError("cannot replace " + target + ": " + std::strerror(errno));  // ENAMETOOLONG, EACCES, ...: not "absent"
  }
  if (S_ISLNK(st.st_mode)) throw OutputError("cannot replace " + target + ": it is a symbolic link (brdfbake replaces only regular files)");
  if (!S_ISREG(st.st_mode)) throw OutputError("cannot replace " + target + ": not a regular file");
  // The mode bits, not access() alone: access(W_OK) succeeds for root whatever the mode.
  if ((st.st_mode & (S_IWUSR | S_IWGRP | S_IWOTH)) == 0 || access(target.c_str(), W_OK) != 0) {
    throw OutputError("cannot replace " + target + ": the file is read-only");
  }
}

void check_writable_directory(const std::string& dir) {
  std::string probe;
  const int fd = create_temporary((fs::path(dir) / "probe").string(), probe);
  if (fd < 0) throw OutputError("cannot write into the directory " + dir + ": " + std::strerror(errno));
  close(fd);
  std::remove(probe.c_str());
}

void ensure_directory(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw OutputError("cannot create the output directory " + dir + ": " +
                      (ec ? ec.message() : "not a directory"));
  }
}

int remove_stale_temporaries(const std::string& dir) {
  int removed = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    // The link itself, never what it names; a directory of that name is no temporary of ours.
    if (is_temporary_name(e.path().filename().string()) && !fs::is_directory(e.symlink_status(ec))) removed += fs::remove(e.path(), ec) ? 1 : 0;
  }
  return removed;
}

void write_text_file(const std::string& path, const std::string& text) {
  AtomicFile file(path);
  file.write(text.data(), text.size());
  file.commit();
}

}  // namespace brdfbake
