#include "io/input.hpp"

#include <fmt/format.h>
#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace cpgwalk {

namespace {

const char* describeMode(mode_t m) {
  if (S_ISDIR(m)) return "a folder";
  if (S_ISCHR(m)) return "a character device";
  if (S_ISBLK(m)) return "a block device";
  if (S_ISFIFO(m)) return "a FIFO";
  if (S_ISSOCK(m)) return "a socket";
  return "not a regular file";
}

}  // namespace

std::string readInputText(const std::filesystem::path& path, const std::string& what,
                          std::uintmax_t max_bytes) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    throw InputError(
        fmt::format("{}: cannot open {} ({})", path.string(), what, std::strerror(errno)));
  if (!S_ISREG(st.st_mode))
    throw InputError(fmt::format("{}: is {}, not a {} (give a regular file)", path.string(),
                                 describeMode(st.st_mode), what));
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
