#include "util/input.hpp"

#include <fmt/format.h>
#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace cpgwalk {

const char* describeFileMode(unsigned mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISLNK(mode)) return "a symbolic link";
  return "not a regular file";
}

std::string readInputText(const std::filesystem::path& path, const std::string& what,
                          std::uintmax_t max_bytes) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    throw InputError(
        fmt::format("{}: cannot open {} ({})", path.string(), what, std::strerror(errno)));
  if (!S_ISREG(st.st_mode))
    throw InputError(fmt::format("{}: is {}, not a {} (give a regular file)", path.string(),
                                 describeFileMode(st.st_mode), what));
  if (std::uintmax_t(st.st_size) > max_bytes)
    throw InputError(fmt::format("{}: is {} bytes; a {} is at most {} bytes", path.string(),
                                 st.st_size, what, max_bytes));
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(
        fmt::format("{}: cannot open {} ({})", path.string(), what, std::strerror(errno)));
  std::string text;
  text.resize(std::size_t(st.st_size));
  in.read(text.data(), std::streamsize(text.size()));
  if (std::size_t(in.gcount()) != text.size())
    throw InputError(fmt::format("{}: {} could not be read whole", path.string(), what));
  return text;
}

}  // namespace cpgwalk
