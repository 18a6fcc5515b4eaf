#include "io/output_dir.hpp"

#include <fmt/format.h>

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <random>

#include "core/error.hpp"
#include "core/log.hpp"

namespace fsi::io {

namespace fs = std::filesystem;

OutputDir::OutputDir(fs::path dir) : dir_(std::move(dir)), staging_(dir_ / ".incomplete") {}

OutputDir::~OutputDir() {
  if (!committed_ && !names_.empty())
    log::warn("run did not finish; partial output kept in {} (earlier results in {} untouched)",
              staging_.string(), dir_.string());
  if (locked_) {
    std::error_code ec;
    fs::remove(dir_ / ".lock", ec);
    // a folder lock() created for a run that wrote nothing (bad input found later) goes too
    if (created_ && fs::is_empty(dir_, ec)) fs::remove(dir_, ec);
  }
}

namespace {

// Creates `file` exclusively with `pid` in it; false if it exists.
bool create_lock(const fs::path& file, long pid) {
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
  if (fd < 0) {
    if (errno == EEXIST) return false;
    throw InputError(fmt::format("{}: cannot create the lock file: {}", file.string(), std::strerror(errno)));
  }
  const std::string text = fmt::format("{}\n", pid);
  const bool ok = ::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
  ::close(fd);
  if (!ok) throw InputError(fmt::format("{}: cannot write the lock file", file.string()));
  return true;
}

// The process id in a lock file (0 if unreadable).
long lock_holder(const fs::path& file) {
  std::ifstream in(file);
  long pid = 0;
  in >> pid;
  return in ? pid : 0;
}

bool process_alive(long pid) {
  return pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM);
}

}  // namespace

void OutputDir::lock() {
  if (locked_) return;
  std::error_code ec;
  created_ = !fs::exists(dir_, ec);
  fs::create_directories(dir_, ec);
  if (ec)
    throw InputError(fmt::format("{}: cannot create the output folder: {}", dir_.string(), ec.message()));
  const fs::path file = dir_ / ".lock";
  const long me = static_cast<long>(::getpid());
  for (int attempt = 0; attempt < 2; ++attempt) {
    if (create_lock(file, me)) {
      locked_ = true;
      return;
    }
    const long holder = lock_holder(file);
    if (process_alive(holder) && holder != me)
      throw InputError(fmt::format(
          "{}: another fsi run (process {}) is writing into this folder; wait for it to finish or choose "
          "another folder with -o (a run that was killed leaves {}: remove it if process {} is not an fsi "
          "run)",
          dir_.string(), holder, file.string(), holder));
    log::warn("{}: taking over the lock of process {}, which no longer runs", dir_.string(), holder);
    fs::remove(file, ec);
  }
  throw InputError(
      fmt::format("{}: cannot take the lock {} (another run keeps taking it)", dir_.string(), file.string()));
}

void OutputDir::check_writable() const {
  // Probe the nearest folder that exists (the staging folder itself, or the ancestor the
  // run would create it in) with a file of a unique name, creating no folder: creating
  // and removing missing parents raced with concurrent runs into sibling folders (one
  // run's clean-up removed a parent another had just created).
  fs::path p = staging_;
  while (!p.empty() && !fs::exists(p)) p = p.parent_path();
  if (p.empty()) p = fs::current_path();
  if (!fs::is_directory(p))
    throw InputError(
        fmt::format("{}: cannot create the output folder: {} is not a folder", dir_.string(), p.string()));
  std::random_device rd;
  const fs::path probe = p / fmt::format(".fsi_write_test_{:08x}{:08x}", rd(), rd());
  const bool ok = static_cast<bool>(std::ofstream(probe) << "probe\n");
  std::error_code ec;
  fs::remove(probe, ec);
  if (!ok)
    throw InputError(fmt::format("{}: the output folder is not writable ({})", dir_.string(), p.string()));
}

fs::path OutputDir::file(const std::string& name) {
  std::error_code ec;
  if (names_.empty()) {
    fs::remove_all(staging_, ec);  // leftovers of an earlier failed run
  }
  const fs::path p = staging_ / name;
  fs::create_directories(p.parent_path(), ec);
  if (ec)
    throw Error(fmt::format("{}: cannot create output folder: {}", p.parent_path().string(), ec.message()));
  if (std::find(names_.begin(), names_.end(), name) == names_.end()) names_.push_back(name);
  return p;
}

void OutputDir::commit() {
  std::error_code ec;
  for (const auto& name : names_) {
    const fs::path from = staging_ / name;
    if (!fs::exists(from)) continue;
    const fs::path to = dir_ / name;
    fs::create_directories(to.parent_path(), ec);
    fs::rename(from, to, ec);
    if (ec) throw Error(fmt::format("cannot move {} to {}: {}", from.string(), to.string(), ec.message()));
  }
  fs::remove_all(staging_, ec);
  committed_ = true;
}

}  // namespace fsi::io
