// Output files appear whole or not at all: written to a temporary file beside the target,
// flushed, then renamed into place. An interrupted or failed run leaves no half-written file:
// SIGINT, SIGTERM and SIGHUP remove the temporary files being written before the process dies;
// after SIGKILL a "<path>.tmp.<pid>" may remain, never a half-written <path>.
#pragma once

#include <fstream>
#include <string>

namespace apfstar {

class AtomicFile {
 public:
  /// Opens "<path>.tmp.<pid>"; raises InputError when the folder is not writable.
  explicit AtomicFile(std::string path);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  /// Removes the temporary file unless commit() succeeded.
  ~AtomicFile();

  [[nodiscard]] std::ostream& stream() { return out_; }
  /// Flushes, closes and renames into place; raises InputError on any failure.
  void commit();

 private:
  std::string path_;
  std::string temp_path_;
  std::ofstream out_;
  bool committed_ = false;
  int slot_ = -1;  ///< in the table of temporary files removed on SIGINT/SIGTERM/SIGHUP
};

/// Writes `text` to `path` atomically.
void write_file_atomically(const std::string& path, const std::string& text);

/// Creates a folder (and its parents) if missing; raises InputError naming it on failure.
void ensure_directory(const std::string& path);

}  // namespace apfstar
