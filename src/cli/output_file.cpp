// Output files written whole or not at all (see output_file.hpp).
#include "cli/output_file.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <vector>

namespace csmp::cli {

namespace {

// "dir/.name.XXXXXX": beside the target, so that the rename stays in one file system.
std::string Template(const std::string& path) {
  std::filesystem::path p(path);
  std::filesystem::path dir = p.parent_path();
  std::string name = "." + p.filename().string() + ".XXXXXX";
  return dir.empty() ? name : (dir / name).string();
}

// mkstemp's file is private (0600); the finished file gets the permissions any new
// file would, the umask's.
void UsualPermissions(int fd) {
  mode_t mask = ::umask(0);
  ::umask(mask);
  if (::fchmod(fd, 0666 & ~mask) != 0) {
    // Keeping 0600 is safe; the output is still written.
  }
}

// Creates a private temporary file beside `path`; its name, or "" with `why`.
std::string CreateBeside(const std::string& path, bool usual_permissions, std::string& why) {
  std::string name = Template(path);
  std::vector<char> buf(name.begin(), name.end());
  buf.push_back('\0');
  int fd = ::mkstemp(buf.data());
  if (fd < 0) {
    why = std::strerror(errno);
    return "";
  }
  if (usual_permissions) UsualPermissions(fd);
  ::close(fd);
  return buf.data();
}

// A path that exists and is not a regular file (/dev/stdout, /dev/full, a FIFO) is
// written in place: it cannot be replaced by a rename.
bool WrittenInPlace(const std::string& path) {
  std::error_code ec;
  auto st = std::filesystem::status(path, ec);
  return !ec && std::filesystem::exists(st) && !std::filesystem::is_regular_file(st);
}

}  // namespace

OutputFile::~OutputFile() {
  if (!committed_ && !tmp_.empty() && tmp_ != path_) {
    file_.close();
    std::remove(tmp_.c_str());
  }
}

bool OutputFile::Open(const std::string& path, std::string& why) {
  path_ = path;
  tmp_ = WrittenInPlace(path) ? path : CreateBeside(path, true, why);
  if (tmp_.empty()) return false;
  file_.open(tmp_, std::ios::binary | std::ios::trunc);
  if (!file_) {
    why = std::strerror(errno);
    return false;
  }
  return true;
}

bool OutputFile::Commit(std::string& why) {
  file_.close();
  if (!file_) {
    why = "write failed (file system full?)";
    return false;
  }
  if (tmp_ != path_ && std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    why = std::strerror(errno);
    return false;
  }
  committed_ = true;
  return true;
}

bool CanCreateBeside(const std::string& path, std::string& why) {
  if (WrittenInPlace(path)) return true;
  const std::string probe = CreateBeside(path, false, why);
  if (probe.empty()) return false;
  ::unlink(probe.c_str());
  return true;
}

}  // namespace csmp::cli
