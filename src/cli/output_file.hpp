// -o FILE: written to a temporary file of its own beside FILE and renamed onto FILE
// when complete, so that FILE is never half-written, whatever stops the run.
#pragma once

#include <fstream>
#include <string>

namespace csmp::cli {

class OutputFile {
 public:
  OutputFile() = default;
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  /// Removes the temporary file if Commit never came.
  ~OutputFile();

  /// Creates the temporary file (mkstemp: unique, so two runs writing the same FILE
  /// never share one). A device or a pipe (/dev/null) is written directly: a rename
  /// would replace it. False with `why` set when it cannot be created.
  bool Open(const std::string& path, std::string& why);
  std::ostream& stream() { return file_; }
  /// The temporary file's name (FILE itself for a device).
  const std::string& temporary() const { return tmp_; }
  /// Closes it and renames it onto FILE; false with `why` if writing failed.
  bool Commit(std::string& why);

 private:
  std::string path_, tmp_;
  std::ofstream file_;
  bool committed_ = false;
};

/// Whether a temporary file can be created in the folder of `path` (the PREPARE
/// file's, checked before a run starts); false with `why` set if not.
bool CanCreateBeside(const std::string& path, std::string& why);

}  // namespace csmp::cli
