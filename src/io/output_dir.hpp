#pragma once
// Output folder with all-or-nothing semantics: files are written to a staging
// folder (<dir>/.incomplete) and moved into <dir> only by commit(). A run that
// fails leaves earlier results in <dir> untouched. lock() makes a run the folder's
// only writer: a second run into the same folder would clear the first one's staged
// files and race it on its checkpoints.

#include <filesystem>
#include <string>
#include <vector>

namespace fsi::io {

class OutputDir {
 public:
  explicit OutputDir(std::filesystem::path dir);
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  /// Throws InputError when the folder cannot be created or written (checked with a
  /// probe file in the nearest existing folder on the way to it; no folder is created).
  /// Call before computing anything.
  void check_writable() const;
  /// Takes <dir>/.lock (created exclusively, holding this process's id), creating <dir>
  /// if needed. InputError naming the folder and the other process's id while another
  /// live process holds it; a lock left by a process that no longer runs is taken over
  /// (with a warning). Released by the destructor.
  void lock();
  /// Path to write `name` (relative, may contain sub-folders) in the staging area.
  std::filesystem::path file(const std::string& name);
  /// Moves every staged file into the final folder (replacing same-named files).
  void commit();
  /// The final folder.
  const std::filesystem::path& dir() const { return dir_; }
  /// Files staged so far (relative names).
  const std::vector<std::string>& files() const { return names_; }

 private:
  std::filesystem::path dir_;
  std::filesystem::path staging_;
  std::vector<std::string> names_;
  bool committed_ = false;
  bool locked_ = false;
  bool created_ = false;  ///< lock() created dir_ (removed again if the run left it empty)
};

}  // namespace fsi::io
