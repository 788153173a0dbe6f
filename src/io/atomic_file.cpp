// SPDX-License-Identifier: MIT
#include "brdfbake/io/atomic_file.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace brdfbake {

AtomicFile::AtomicFile(std::string target) : target_(std::move(target)) {
  const fs::path p(target_);
  const std::string stem = p.stem().string(), ext = p.extension().string();
  // The process id keeps two bakes into one directory apart (and the stale-file sweep off a live one's files).
  temp_ = (p.parent_path() / ("." + stem + ".brdfbake-tmp." + std::to_string(getpid()) + ext)).string();
}

namespace {

thread_local OutputBatch* current_batch = nullptr;

void rename_into_place(const std::string& temp, const std::string& target) {
  check_replaceable(target);
  if (std::rename(temp.c_str(), target.c_str()) != 0) {
    throw OutputError("cannot write " + target + ": " + std::strerror(errno));
  }
}

}  // namespace

AtomicFile::~AtomicFile() {
  if (!committed_) std::remove(temp_.c_str());
}

void AtomicFile::commit() {
  if (current_batch) {
    current_batch->pending_.push_back({temp_, target_});  // checked and renamed by its commit()
  } else {
    rename_into_place(temp_, target_);
  }
  committed_ = true;
}

OutputBatch::OutputBatch() : outer_(current_batch) { current_batch = this; }

OutputBatch::~OutputBatch() {
  current_batch = outer_;
  for (const Pending& p : pending_) std::remove(p.temp.c_str());
}

void OutputBatch::commit() {
  current_batch = outer_;
  std::vector<Pending> pending = std::move(pending_);
  pending_.clear();
  for (size_t i = 0; i < pending.size(); ++i) {
    try {
      rename_into_place(pending[i].temp, pending[i].target);
    } catch (...) {
      for (size_t j = i; j < pending.size(); ++j) std::remove(pending[j].temp.c_str());
      throw;
    }
  }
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
  struct stat st {};
  if (lstat(target.c_str(), &st) != 0) return;  // absent: nothing to replace
  if (!S_ISREG(st.st_mode)) throw OutputError("cannot replace " + target + ": not a regular file");
  // The mode bits, not access() alone: access(W_OK) succeeds for root whatever the mode.
  if ((st.st_mode & (S_IWUSR | S_IWGRP | S_IWOTH)) == 0 || access(target.c_str(), W_OK) != 0) {
    throw OutputError("cannot replace " + target + ": the file is read-only");
  }
}

void check_writable_directory(const std::string& dir) {
  const std::string probe = (fs::path(dir) / (".probe.brdfbake-tmp." + std::to_string(getpid()))).string();
  const int fd = open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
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

namespace {

/// Whether `name` is a temporary of ours whose process has ended: ".STEM.brdfbake-tmp[.PID].EXT".
bool stale_temporary(const std::string& name) {
  const std::string tag = ".brdfbake-tmp";
  const size_t at = name.find(tag);
  if (name.size() < 2 || name[0] != '.' || at == std::string::npos) return false;
  const std::string rest = name.substr(at + tag.size());  // ".PID.EXT", or ".EXT" from before PIDs were named
  char* end = nullptr;
  const long pid = rest.size() > 1 ? std::strtol(rest.c_str() + 1, &end, 10) : 0;
  if (pid <= 0 || end == rest.c_str() + 1 || *end != '.') return true;
  return pid != getpid() && kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
}

}  // namespace

int remove_stale_temporaries(const std::string& dir) {
  int removed = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (e.is_regular_file(ec) && stale_temporary(e.path().filename().string())) removed += fs::remove(e.path(), ec) ? 1 : 0;
  }
  return removed;
}

void write_text_file(const std::string& path, const std::string& text) {
  AtomicFile file(path);
  {
    std::ofstream out(file.temp_path(), std::ios::binary);
    out << text;
    out.flush();
    if (!out) throw OutputError("cannot write " + path + ": " + std::strerror(errno));
  }
  file.commit();
}

}  // namespace brdfbake
