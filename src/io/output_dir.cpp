#include "io/output_dir.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>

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
  std::vector<fs::path> created;  // innermost last
  for (fs::path p = staging_; !p.empty() && !fs::exists(p); p = p.parent_path()) {
    created.insert(created.begin(), p);
    if (p == p.parent_path()) break;
  }
  const auto undo = [&] {
    std::error_code ignored;
    for (auto it = created.rbegin(); it != created.rend(); ++it) fs::remove(*it, ignored);
  };
  std::error_code ec;
  fs::create_directories(staging_, ec);
  if (ec) {
    undo();
    throw InputError(fmt::format("{}: cannot create the output folder: {}", dir_.string(), ec.message()));
  }
  const fs::path probe = staging_ / ".write_test";
  const bool ok = static_cast<bool>(std::ofstream(probe) << "probe\n");
  fs::remove(probe, ec);
  undo();
  if (!ok) throw InputError(fmt::format("{}: the output folder is not writable", dir_.string()));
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
