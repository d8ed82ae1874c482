#include "io/output.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <future>
#include <sstream>
#include <system_error>

#include "cpgwalk/version.hpp"
#include "io/memory.hpp"

namespace cpgwalk {

namespace fs = std::filesystem;

AtomicFile::AtomicFile(fs::path path) : path_(std::move(path)) {
  tmp_ = path_;
  tmp_ += fmt::format(".tmp.{}", ::getpid());
  out_.open(tmp_, std::ios::binary | std::ios::trunc);
  if (!out_)
    throw OutputError(fmt::format("{}: cannot write ({})", path_.string(), std::strerror(errno)));
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    out_.close();
    std::error_code ec;
    fs::remove(tmp_, ec);
  }
}

void AtomicFile::commit() {
  out_.flush();
  const bool ok = bool(out_);
  out_.close();
  if (!ok) throw OutputError(fmt::format("{}: write failed", path_.string()));
  std::error_code ec;
  fs::rename(tmp_, path_, ec);
  if (ec)
    throw OutputError(
        fmt::format("{}: cannot rename into place ({})", path_.string(), ec.message()));
  committed_ = true;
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
  const fs::path probe = dir / fmt::format(".cpgwalk-write-probe.{}", ::getpid());
  {
    std::ofstream f(probe);
    if (!f)
      throw OutputError(fmt::format("{}: output folder is not writable ({})", dir.string(),
                                    std::strerror(errno)));
  }
  fs::remove(probe, ec);
}

fs::path sidecarPath(const fs::path& data_file) {
  fs::path p = data_file;
  p.replace_extension(".params.toml");
  return p;
}

std::string Provenance::header(const fs::path& output) const {
  return fmt::format("written by cpgwalk {}\ncommand: {}\noutput: {}\n", kVersion, command,
                     output.filename().string());
}

void writeSidecar(const fs::path& data_file, const Params& p, const Provenance& prov) {
  writeTextFile(sidecarPath(data_file), formatParams(p, prov.header(data_file)));
}

void writeTextFile(const fs::path& path, const std::string& text) {
  AtomicFile f(path);
  f.stream() << text;
  f.commit();
}

std::string readTextFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw OutputError(fmt::format("{}: cannot open", path.string()));
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string joinCommand(int argc, char** argv) {
  std::string out;
  for (int i = 0; i < argc; ++i) {
    std::string a = argv[i];
    if (i == 0) a = fs::path(a).filename().string();
    if (a.find_first_of(" \t\"'") != std::string::npos) a = "'" + a + "'";
    out += (i ? " " : "") + a;
  }
  return out;
}

namespace {

// the shortest text that reads back as x
void appendNumber(std::string& out, double x) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, x);
  out.append(buf, r.ptr);
}

}  // namespace

std::string formatNumber(double x) {
  std::string s;
  appendNumber(s, x);
  return s;
}

CsvTable::CsvTable(std::vector<std::string> columns) : columns_(std::move(columns)) {}

void CsvTable::reserveRows(size_t rows) {
  values_.reserve(rows * columns_.size());
  adviseHugePages(values_);
}

void CsvTable::prepareRows(size_t rows) {
  populateElements(values_, values_.size(), rows * columns_.size());
}

void CsvTable::addRow(const std::vector<double>& row) {
  if (row.size() != columns_.size())
    throw std::logic_error(
        fmt::format("CsvTable: row of {} values for {} columns", row.size(), columns_.size()));
  values_.insert(values_.end(), row.begin(), row.end());
}

size_t CsvTable::getBlockRows(size_t columns) {
  return std::max<size_t>(1, (1 << 20) / (20 * columns + 1));
}

void CsvTable::appendRows(std::string& text, size_t r0, size_t r1) const {
  const size_t n = columns_.size();
  for (size_t k = r0 * n; k < r1 * n; ++k) {
    appendNumber(text, values_[k]);
    text += (k + 1) % n ? ',' : '\n';
  }
}

void CsvTable::writeTo(std::ostream& out) const {
  std::string header;
  for (size_t i = 0; i < columns_.size(); ++i) header += (i ? "," : "") + columns_[i];
  out << header << '\n';
  // blocks of about 1 MB of text, two at a time: this thread formats one while a second thread
  // formats the next (a long walk's log is formatting-bound); written in order, so the bytes
  // do not depend on the threads. The two buffers (up to 25 characters a number) are reused.
  const size_t n = columns_.size(), n_rows = rows(), block = getBlockRows(n);
  std::string first, second;
  for (std::string* text : {&first, &second}) {
    text->reserve(std::min(n_rows, block) * n * 25 + 64);
    populateElements(*text, 0, text->capacity());
  }
  for (size_t r = 0; r < n_rows && out; r += 2 * block) {
    const size_t mid = std::min(r + block, n_rows), end = std::min(r + 2 * block, n_rows);
    first.clear();
    second.clear();
    auto formatSecond = [&, mid, end] { appendRows(second, mid, end); };
    std::future<void> other;
    if (mid < end) {
      try {
        other = std::async(std::launch::async, formatSecond);
      } catch (const std::system_error&) {  // no thread to be had: this one does both
        other = std::async(std::launch::deferred, formatSecond);
      }
    }
    appendRows(first, r, mid);
    out << first;
    if (other.valid()) {
      other.get();
      out << second;
    }
  }
}

std::string CsvTable::str() const {
  std::ostringstream out;
  writeTo(out);
  return out.str();
}

void CsvTable::write(const fs::path& path, const Params& p, const Provenance& prov) const {
  // both files are complete before either is renamed into place
  AtomicFile data(path), side(sidecarPath(path));
  writeTo(data.stream());
  side.stream() << formatParams(p, prov.header(path));
  data.commit();
  side.commit();
}

}  // namespace cpgwalk
