#include "files/output.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <future>
#include <iostream>
#include <memory>
#include <mutex>
#include <sstream>
#include <system_error>

#include "cpgwalk/version.hpp"
#include "files/sidecar.hpp"
#include "io/memory.hpp"
#include "io/table.hpp"
#include "util/input.hpp"

namespace cpgwalk {

namespace fs = std::filesystem;

namespace {

// the comment line before a sidecar's [units] table

// the errno text of the last failed call, or what the folder says when errno says nothing
std::string describeWriteFailure(const fs::path& path, int err) {
  if (err != 0) return std::strerror(err);
  struct statvfs vfs {};
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  if (::statvfs(dir.c_str(), &vfs) == 0 && vfs.f_bavail == 0) return std::strerror(ENOSPC);
  return "input/output error";
}

// an exclusive lock of a folder (flock on the folder itself: no lock file is left behind)
class FolderLock {
 public:
  explicit FolderLock(const fs::path& dir) {
    fd_ = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd_ >= 0 && ::flock(fd_, LOCK_EX) != 0) {
      ::close(fd_);
      fd_ = -1;  // a folder that cannot be locked (some network file systems): rename unlocked
    }
  }
  ~FolderLock() {
    if (fd_ >= 0) ::close(fd_);  // closing releases the lock
  }
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace

std::string formatOneLine(const std::string& text) {
  // a value ends at a space, a quote, '=' or ','
  const char* const kEnds = " '\"=,";
  std::string out;
  size_t at = 0;
  while (at < text.size()) {
    const size_t end = std::min(text.find_first_of(kEnds, at), text.size());
    const size_t n = end - at, shown = std::min(n, kMaxMessageWord);
    for (size_t i = at; i < at + shown; ++i) {
      const auto c = static_cast<unsigned char>(text[i]);
      if (c < 0x20 || c == 0x7f)
        out += fmt::format("\\x{:02x}", c);
      else
        out += char(c);
    }
    if (n > shown) out += fmt::format("... ({} characters)", n);
    if (end < text.size()) out += text[end];
    at = end + 1;
  }
  return out;
}

void checkStandardOutput() {
  // a write that failed before left its errno (printing is what a program does last)
  const int earlier = std::ferror(stdout) || !std::cout ? errno : 0;
  errno = 0;
  std::cout.flush();  // through stdio's buffer
  const int at_cout = errno;
  const bool flushed = std::fflush(stdout) == 0 && at_cout == 0;
  const int now = at_cout != 0 ? at_cout : errno;
  if (flushed && !std::ferror(stdout) && std::cout) return;
  const int err = !flushed && now != 0 ? now : earlier != 0 ? earlier : EIO;
  throw WriteError(fmt::format("standard output: write failed ({})", std::strerror(err)));
}

std::string describeNonRegularFile(const fs::path& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) return "";  // a new name
  return S_ISREG(st.st_mode) ? "" : describeFileMode(st.st_mode);
}

namespace {

// the inputs of this run (RunFiles::check, declareRunInput): each file's identity and option
struct RunInput {
  dev_t dev;
  ino_t ino;
  std::string path;  // compared by what it names now: a file this run replaced frees its inode
  std::string role;
  bool params;  // read by --params: a parameter file, read whole before any work
};

// the option that reads a run's parameter file
const char* const kParamsOption = "--params";
std::mutex g_inputs_mutex;
std::vector<RunInput> g_inputs;
// the files this run wrote (startRunOutputs), by the names they were written under: a file
// written again under its own name is the same output rewritten (a record updated as a search
// goes on), under another name a second output that would replace the first. Compared by what
// each name is now (a replaced file's inode may be reused by a later one).
bool g_one_run = false;
std::vector<std::string> g_written;

}  // namespace

void declareRunInput(const fs::path& path, const std::string& option) {
  struct stat st {};
  if (path.empty() || ::stat(path.c_str(), &st) != 0) return;  // a missing input: its reader says
  if (!S_ISREG(st.st_mode))
    throw InputError(fmt::format("{}: '{}' is {}, not a regular file; give a regular file", option,
                                 path.string(), describeFileMode(st.st_mode)));
  const std::lock_guard<std::mutex> lock(g_inputs_mutex);
  g_inputs.push_back({st.st_dev, st.st_ino, path.string(),
                      fmt::format("{} '{}'", option, path.string()), option == kParamsOption});
}

void startRunOutputs() {
  const std::lock_guard<std::mutex> lock(g_inputs_mutex);
  g_one_run = true;
}

void noteRunOutput(const fs::path& path) {
  const std::lock_guard<std::mutex> lock(g_inputs_mutex);
  if (g_one_run && std::find(g_written.begin(), g_written.end(), path.string()) == g_written.end())
    g_written.push_back(path.string());
}

void checkOutputPath(const fs::path& path, const std::string& option, bool params_file) {
  if (path.empty()) throw OutputError(fmt::format("{}: empty file name", option));
  const std::string name = path.string();
  if (name.back() == '/' || path.filename() == "." || path.filename() == "..")
    throw OutputError(fmt::format("{}: '{}' names a folder; give a file name", option, name));
  if (const std::string kind = describeNonRegularFile(path); !kind.empty())
    throw OutputError(fmt::format("{}: '{}' is {}; give a new file name or a regular file", option,
                                  path.string(), kind));
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return;
  const std::lock_guard<std::mutex> lock(g_inputs_mutex);
  for (const auto& in : g_inputs) {
    // the input as it is now: one this run replaced (a rerun's sidecar) may have left its inode
    // to a new file, which is not the input
    struct stat now {};
    const bool still =
        ::stat(in.path.c_str(), &now) == 0 && now.st_dev == in.dev && now.st_ino == in.ino;
    if (still && in.dev == st.st_dev && in.ino == st.st_ino && !(params_file && in.params))
      throw OutputError(
          fmt::format("{} '{}' is the same file as {}, an input of this run; give "
                      "another name",
                      option, path.string(), in.role));
  }
  for (const std::string& w : g_written) {
    struct stat ws {};
    if (w != path.string() && ::stat(w.c_str(), &ws) == 0 && ws.st_dev == st.st_dev &&
        ws.st_ino == st.st_ino)
      throw OutputError(
          fmt::format("{} '{}' is '{}', which another output of this run wrote; give another name",
                      option, path.string(), w));
  }
}

RunFiles& RunFiles::addInput(const fs::path& path, const std::string& option) {
  if (!path.empty()) files_.push_back({path, option, false, false});
  return *this;
}

RunFiles& RunFiles::addOutput(const fs::path& path, const std::string& option, bool with_sidecar) {
  if (path.empty()) return *this;
  files_.push_back({path, option, true, false});
  if (with_sidecar) files_.push_back({sidecarPath(path), "the sidecar of " + option, true, true});
  return *this;
}

void RunFiles::check() const {
  // one identity per file: (device, inode) when it exists (hard links too), else the full path
  auto identity = [](const fs::path& p) {
    struct stat st {};
    if (::stat(p.c_str(), &st) == 0) return fmt::format("inode {}:{}", st.st_dev, st.st_ino);
    std::error_code ec;
    const fs::path full = fs::weakly_canonical(fs::absolute(p, ec), ec);
    return "path " + (ec ? p.lexically_normal().string() : full.string());
  };
  // the inputs first (a FIFO, a device or a folder is refused before any work), recorded for
  // every output of the run (checkOutputPath)
  for (const auto& f : files_)
    if (!f.output) declareRunInput(f.path, f.role);
  std::vector<std::string> ids;
  for (const auto& f : files_) {
    if (f.output) checkOutputPath(f.path, f.role, f.sidecar);
    ids.push_back(identity(f.path));
  }
  // a sidecar may replace the parameter file read (a rerun line's --params is the sidecar of the
  // output it makes again): the file is read whole before any work, the sidecar written anew
  auto rereads = [](const Entry& a, const Entry& b) {
    return (a.sidecar && !b.output && b.role == kParamsOption) ||
           (b.sidecar && !a.output && a.role == kParamsOption);
  };
  for (size_t i = 0; i < files_.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (ids[i] == ids[j] &&
          (files_[i].output || files_[j].output) &&  // an input read twice: fine
          !rereads(files_[i], files_[j]))
        throw OutputError(fmt::format("{} '{}' is the same file as {} '{}'; give another name",
                                      files_[i].role, files_[i].path.string(), files_[j].role,
                                      files_[j].path.string()));
}

FdBuffer::~FdBuffer() {
  if (fd_ >= 0) ::close(fd_);
}

void FdBuffer::adopt(int fd) {
  fd_ = fd;
}

bool FdBuffer::writeAll(const char* s, size_t n) {
  while (n > 0 && error_ == 0) {
    const ssize_t w = ::write(fd_, s, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      error_ = errno;
    } else {
      s += w;
      n -= size_t(w);
    }
  }
  return error_ == 0;
}

bool FdBuffer::flushBuffer() {
  const bool ok = writeAll(pbase(), size_t(pptr() - pbase()));
  setp(buf_, buf_ + sizeof buf_);
  return ok;
}

FdBuffer::int_type FdBuffer::overflow(int_type c) {
  if (!flushBuffer()) return traits_type::eof();
  if (!traits_type::eq_int_type(c, traits_type::eof())) {
    *pptr() = traits_type::to_char_type(c);
    pbump(1);
  }
  return traits_type::not_eof(c);
}

std::streamsize FdBuffer::xsputn(const char* s, std::streamsize n) {
  if (n <= epptr() - pptr()) {
    std::memcpy(pptr(), s, size_t(n));
    pbump(int(n));
    return n;
  }
  if (!flushBuffer() || !writeAll(s, size_t(n))) return 0;
  return n;
}

int FdBuffer::sync() {
  return flushBuffer() ? 0 : -1;
}

bool FdBuffer::close() {
  if (fd_ < 0) return error_ == 0;
  flushBuffer();
  if (::close(fd_) != 0 && error_ == 0) error_ = errno;
  fd_ = -1;
  return error_ == 0;
}

AtomicFile::AtomicFile(fs::path path, bool params_file)
    : path_(std::move(path)), params_file_(params_file) {
  checkOutputPath(path_, "output", params_file_);
  buf_.adopt(createTempFile(path_, tmp_));
}

AtomicFile::~AtomicFile() = default;  // tmp_ removes the temporary unless it was renamed

void AtomicFile::finish() {
  if (finished_) return;
  out_.flush();
  if (!buf_.close() || !out_)
    throw WriteError(fmt::format("{}: write failed ({})", path_.string(),
                                 describeWriteFailure(path_, buf_.error())));
  finished_ = true;
}

void AtomicFile::commit() {
  commitTogether({this});
}

void commitTogether(const std::vector<AtomicFile*>& files) {
  // every file written whole before any is renamed (a full disk fails here: nothing replaced)
  for (AtomicFile* f : files) f->finish();
  // lock every folder involved (sorted, so that two runs lock in the same order)
  std::vector<std::string> dirs;
  for (AtomicFile* f : files) {
    std::error_code ec;
    const fs::path d = fs::absolute(f->path_, ec).parent_path();
    dirs.push_back(d.string());
  }
  std::sort(dirs.begin(), dirs.end());
  dirs.erase(std::unique(dirs.begin(), dirs.end()), dirs.end());
  std::vector<std::unique_ptr<FolderLock>> locks;
  for (const auto& d : dirs) locks.push_back(std::make_unique<FolderLock>(d));
  // every target checked before any is renamed: it may have become something else since the
  // run started (a symbolic link, a folder)
  for (AtomicFile* f : files) checkOutputPath(f->path_, "output", f->params_file_);
  auto renameIntoPlace = [](AtomicFile* f) {
    if (::rename(f->tmp_.path().c_str(), f->path_.c_str()) != 0)
      throw WriteError(fmt::format("{}: cannot rename into place ({})", f->path_.string(),
                                   std::strerror(errno)));
    f->tmp_.release();
    noteRunOutput(f->path_);
  };
  // each data file with its sidecar: the old sidecar moved aside, the data renamed, then the
  // new sidecar. Stopped anywhere (a signal, a failure), a data file has its own run's sidecar
  // or none, never another run's; a failed data rename puts the old sidecar back.
  std::vector<bool> done(files.size(), false);
  auto isSidecarOfAnother = [&](size_t i) {
    for (size_t j = 0; j < files.size(); ++j)
      if (j != i && files[i]->path_ == sidecarPath(files[j]->path_)) return true;
    return false;
  };
  for (size_t i = 0; i < files.size(); ++i) {
    if (done[i] || isSidecarOfAnother(i)) continue;  // a sidecar goes with its file
    size_t side = files.size();
    for (size_t j = 0; j < files.size(); ++j)
      if (j != i && files[j]->path_ == sidecarPath(files[i]->path_)) side = j;
    TempPath aside;  // removed at the end of the pair, and on a signal
    if (side < files.size()) {
      ::close(createTempFile(files[side]->path_, aside, ".old"));
      if (::rename(files[side]->path_.c_str(), aside.path().c_str()) != 0 && errno != ENOENT)
        throw WriteError(fmt::format("{}: cannot move the old sidecar aside ({})",
                                     files[side]->path_.string(), std::strerror(errno)));
    }
    try {
      renameIntoPlace(files[i]);
    } catch (...) {
      if (side < files.size() && ::rename(aside.path().c_str(), files[side]->path_.c_str()) == 0)
        aside.release();
      throw;
    }
    done[i] = true;
    if (side < files.size()) {
      renameIntoPlace(files[side]);
      done[side] = true;
    }
  }
}

void refuseForeignFile(const fs::path& path, const std::string& option,
                       const std::string& own_start) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) return;  // a new name
  std::string start(own_start.size(), '\0');
  std::ifstream in(path, std::ios::binary);
  in.read(start.data(), std::streamsize(start.size()));
  if (S_ISREG(st.st_mode) && in.gcount() == std::streamsize(start.size()) && start == own_start)
    return;
  throw OutputError(fmt::format(
      "{}: '{}' exists and is not a file cpgwalk wrote; give another name or --force to replace "
      "it",
      option, path.string()));
}

bool isOwnOutput(const fs::path& path) {
  const fs::path side = sidecarPath(path);
  std::error_code ec;
  if (!fs::is_regular_file(side, ec)) return false;
  try {
    const Sidecar s = readSidecar(side);
    return !s.version.empty() && s.output == path.filename().string();
  } catch (const InputError&) {
    return false;
  }
}

void ensureWritableDir(const fs::path& dir_in) {
  const fs::path dir = dir_in.empty() ? fs::path(".") : dir_in;
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw OutputError(fmt::format("{}: output folder is not a folder", dir.string()));
  fs::create_directories(dir, ec);
  if (ec)
    throw OutputError(
        fmt::format("{}: cannot create output folder ({})", dir.string(), ec.message()));
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    throw OutputError(
        fmt::format("{}: output folder is not writable ({})", dir.string(), std::strerror(errno)));
}

fs::path sidecarPath(const fs::path& data_file) {
  fs::path p = data_file;
  p += ".params.toml";
  return p;
}

std::string Provenance::calcRerunLine(const fs::path& output) const {
  if (rerun.empty()) return "";
  std::vector<std::string> words;
  const size_t head = std::min(rerun_command_words, rerun.size());
  words.insert(words.end(), rerun.begin(), rerun.begin() + long(head));
  words.push_back("--params");
  words.push_back(sidecarPath(output).string());
  words.insert(words.end(), rerun.begin() + long(head), rerun.end());
  return joinWords(words);
}

void Provenance::setRerunOption(const std::string& name, const std::string& value,
                                const std::string& before) {
  const auto first = rerun.begin() + long(std::min(rerun_command_words, rerun.size()));
  if (auto it = std::find(first, rerun.end(), name); it != rerun.end() && it + 1 != rerun.end()) {
    *(it + 1) = value;
    return;
  }
  rerun.insert(std::find(first, rerun.end(), before), {name, value});
}

std::string Provenance::header(const fs::path& output, const fs::path& made_with) const {
  std::string h = fmt::format("written by cpgwalk {}\ncommand: {}\noutput: {}\n", kVersion, command,
                              output.filename().string());
  const std::string again = calcRerunLine(made_with.empty() ? output : made_with);
  if (!again.empty()) h += "rerun: " + again + "\n";
  if (!outcome.empty()) h += "outcome: " + outcome + "\n";
  return h;
}

ColumnUnits calcHeaderUnits(const std::string& csv_text, const UnitLookup& unit_of) {
  ColumnUnits out;
  for (const std::string& c : splitCsvLine(csv_text.substr(0, csv_text.find('\n'))))
    out.push_back({c, unit_of(c)});
  return out;
}

std::string formatUnitsTable(const ColumnUnits& units) {
  std::string out;
  for (const auto& u : units)
    if (!u.unit.empty()) out += fmt::format("\"{}\" = \"{}\"\n", u.column, u.unit);
  if (out.empty()) return "";
  return fmt::format("\n{}\n[{}]\n", kUnitsComment, kUnitsSection) + out;
}

void OutputSet::add(const fs::path& path, const std::function<void(std::ostream&)>& fill,
                    bool params_file) {
  files_.push_back(std::make_unique<AtomicFile>(path, params_file));
  fill(files_.back()->stream());
  files_.back()->finish();
}

void OutputSet::addSidecar(const fs::path& path, const Params& p, const Provenance& prov,
                           const ColumnUnits& units) {
  add(
      sidecarPath(path),
      [&](std::ostream& out) {
        out << formatParams(p, prov.header(path)) << formatUnitsTable(units);
      },
      true);
}

void OutputSet::addWithSidecar(const fs::path& path, const std::string& text, const Params& p,
                               const Provenance& prov, const ColumnUnits& units) {
  addText(path, text);
  addSidecar(path, p, prov, units);
}

void OutputSet::addText(const fs::path& path, const std::string& text) {
  add(path, [&](std::ostream& out) { out << text; });
}

void OutputSet::commit() {
  std::vector<AtomicFile*> files;
  for (const auto& f : files_) files.push_back(f.get());
  commitTogether(files);
}

void writeWithSidecar(const fs::path& path, const std::string& text, const Params& p,
                      const Provenance& prov, const ColumnUnits& units) {
  OutputSet out;
  out.addWithSidecar(path, text, p, prov, units);
  out.commit();
}

void writeTextFile(const fs::path& path, const std::string& text) {
  OutputSet out;
  out.addText(path, text);
  out.commit();
}

void writeParamFile(const fs::path& path, const std::string& text) {
  OutputSet out;
  out.add(
      path, [&](std::ostream& o) { o << text; }, true);
  out.commit();
}

std::string readTextFile(const fs::path& path) {
  try {
    return readInputText(path, "file");
  } catch (const InputError& e) {
    throw OutputError(e.what());
  }
}

std::vector<std::string> splitWords(const std::string& line) {
  std::vector<std::string> words;
  std::string w;
  bool in_word = false, quoted = false;
  for (char c : line) {
    if (quoted) {
      if (c == '\'')
        quoted = false;
      else
        w += c;
    } else if (c == '\'') {
      quoted = in_word = true;
    } else if (c == ' ' || c == '\t') {
      if (in_word) words.push_back(w);
      w.clear();
      in_word = false;
    } else if (c == '\\') {
      in_word = true;  // joinWords writes only the \' of '\''
    } else {
      w += c;
      in_word = true;
    }
  }
  if (in_word) words.push_back(w);
  return words;
}

namespace {

// the words after the command, without --params and the ignored options (each with its values:
// the words up to the next option)
std::vector<std::string> filterOptions(const std::vector<std::string>& words, size_t head,
                                       std::vector<std::string> ignored) {
  ignored.push_back("--params");
  std::vector<std::string> out;
  for (size_t i = head; i < words.size(); ++i) {
    if (std::find(ignored.begin(), ignored.end(), words[i]) != ignored.end()) {
      while (i + 1 < words.size() && words[i + 1].rfind("--", 0) != 0) ++i;
      continue;
    }
    out.push_back(words[i]);
  }
  return out;
}

}  // namespace

std::string findSidecarDifference(const fs::path& part, const Params& p, const Provenance& prov,
                                  const std::vector<std::string>& ignored) {
  const fs::path side = sidecarPath(part);
  if (!fs::is_regular_file(side))
    return fmt::format("{}: its sidecar {} is missing", part.string(), side.string());
  const Sidecar sc = readSidecar(side);
  const std::string &version = sc.version, &rerun = sc.rerun, &body = sc.parameters;
  if (version != kVersion)
    return fmt::format("{}: made by cpgwalk {}, this is {}", part.string(),
                       version.empty() ? "(unknown)" : version, kVersion);
  // the parameters: the first line that differs
  std::istringstream mine(formatParams(p, "")), theirs(body);
  for (std::string a, b;;) {
    const bool more_a = bool(std::getline(mine, a)), more_b = bool(std::getline(theirs, b));
    if (!more_a && !more_b) break;
    if (a != b)
      return fmt::format("{}: its parameters differ: '{}' where this run has '{}'", part.string(),
                         b.substr(0, b.find("  #")), a.substr(0, a.find("  #")));
  }
  if (rerun.empty()) return fmt::format("{}: its sidecar has no rerun line", part.string());
  const std::vector<std::string> theirs_opt = filterOptions(splitWords(rerun),
                                                            prov.rerun_command_words, ignored),
                                 mine_opt =
                                     filterOptions(prov.rerun, prov.rerun_command_words, ignored);
  if (theirs_opt != mine_opt)
    return fmt::format("{}: made with the options '{}', this run has '{}'", part.string(),
                       joinWords(theirs_opt), joinWords(mine_opt));
  return "";
}

std::string joinWords(const std::vector<std::string>& words) {
  std::string out;
  for (size_t i = 0; i < words.size(); ++i) {
    std::string a = words[i];
    if (a.empty() || a.find_first_of(" \t\"'\\$`*?[]{}()<>|&;#~!") != std::string::npos) {
      std::string q = "'";
      for (char c : a) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
      a = q + "'";
    }
    out += (i ? " " : "") + a;
  }
  return out;
}

std::string joinCommand(int argc, char** argv) {
  std::vector<std::string> words(argv, argv + argc);
  if (!words.empty()) words[0] = fs::path(words[0]).filename().string();
  return joinWords(words);
}

void addTable(OutputSet& outputs, const CsvTable& table, const fs::path& path, const Params& p,
              const Provenance& prov, const UnitLookup& fallback) {
  outputs.add(path, [&](std::ostream& out) { table.writeTo(out); });
  outputs.addSidecar(path, p, prov, table.units(fallback));
}

void writeTable(const CsvTable& table, const fs::path& path, const Params& p,
                const Provenance& prov, const UnitLookup& fallback) {
  // both files are complete before either is renamed into place
  OutputSet outputs;
  addTable(outputs, table, path, p, prov, fallback);
  outputs.commit();
}

}  // namespace cpgwalk
