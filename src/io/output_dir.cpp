#include "io/output_dir.hpp"

#include <fmt/format.h>

#include <algorithm>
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
