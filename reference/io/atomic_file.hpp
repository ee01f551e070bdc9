// A file that appears under its name only when complete: the text goes to "<path>.tmp.<pid>"
// and commit() renames it onto <path> (atomic on POSIX within one file system). Destroying an
// uncommitted AtomicFile removes the temporary, so a failed or interrupted run leaves either
// the previous file or nothing, never a half-written one.
#pragma once

#include <fstream>
#include <string>

namespace demkit::ref::io {

class AtomicFile {
public:
  // Creates the parent directories; throws std::runtime_error when the file cannot be opened.
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  // Flushes, closes and renames; throws std::runtime_error on a write or rename failure.
  void commit();
  const std::string& path() const { return path_; }
  bool committed() const { return committed_; }

private:
  std::string path_, tmp_;
  std::ofstream out_;
  bool committed_ = false;
};

// True for a name of the form "<file>.tmp.<digits>": an AtomicFile's temporary, which a killed
// process leaves behind.
bool is_atomic_temporary(const std::string& file_name);

// Writes `text` to `path` through an AtomicFile.
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace demkit::ref::io
