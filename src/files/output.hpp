#pragma once
// Output files that are never half-written, each with the parameters that produced it.
//
// AtomicFile writes to a new temporary "<path>.tmp.<pid>.<random>" (created with O_EXCL:
// files/temp_file.hpp) and renames onto <path> in commit(); if it is destroyed uncommitted (an
// exception, a failed run, SIGINT or SIGTERM: files/temp_file.hpp) the temporary is removed.
// Every data file gets a sidecar "<file>.params.toml" (walk.csv -> walk.csv.params.toml: two
// outputs never share one) with the program version, the command, the command that reruns it
// from the sidecar alone and the fully resolved parameters. A file and its sidecar are renamed
// into place together (commitTogether): the file never sits beside another run's sidecar.
//
// An output path must be a regular file or a new name (never a device, FIFO, folder or
// symbolic link: renaming onto one would replace it), and no two files of one run (inputs,
// outputs, sidecars) may be the same file: RunFiles checks both before any work starts.

#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "files/temp_file.hpp"
#include "io/csv_table.hpp"
#include "io/errors.hpp"
#include "params/params.hpp"

namespace cpgwalk {

// An error's text as one line: every control character (a newline too) as \xNN, and every
// value (a run without spaces, quotes, '=' and ',') longer than kMaxMessageWord characters cut
// there, its length stated: "aaaa... (100000 characters)".
constexpr size_t kMaxMessageWord = 200;
std::string formatOneLine(const std::string& text);

// Flushes standard output (std::cout and stdio) and throws WriteError "standard output: write
// failed (<cause>)" when anything written to it was lost.
void checkStandardOutput();

// A stream buffer over a file descriptor that keeps the errno of its first failed write, so
// that a failure names its cause ("No space left on device"), which std::ofstream loses.
class FdBuffer : public std::streambuf {
 public:
  FdBuffer() { setp(buf_, buf_ + sizeof buf_); }
  ~FdBuffer() override;
  void adopt(int fd);                   // writes to fd, which it closes
  bool close();                         // flushes and closes; false: error() says why
  int error() const { return error_; }  // errno of the first failure, 0 if none

 protected:
  int_type overflow(int_type c) override;
  std::streamsize xsputn(const char* s, std::streamsize n) override;
  int sync() override;

 private:
  bool writeAll(const char* s, size_t n);
  bool flushBuffer();
  int fd_ = -1;
  int error_ = 0;
  char buf_[1 << 16];
};

class AtomicFile {
 public:
  // checks the target (checkOutputPath; params_file: a parameter file, a sidecar or an update of
  // --params, which may replace the run's --params) and opens the temporary; throws OutputError
  explicit AtomicFile(std::filesystem::path path, bool params_file = false);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  const std::filesystem::path& path() const { return path_; }
  // flushes, checks the stream and renames the temporary onto the target; throws OutputError
  // naming the cause (e.g. "No space left on device")
  void commit();
  // flushes and closes the temporary; throws OutputError when it could not be written whole
  void finish();

 private:
  friend void commitTogether(const std::vector<AtomicFile*>& files);
  std::filesystem::path path_;
  TempPath tmp_;
  FdBuffer buf_;
  std::ostream out_{&buf_};
  bool params_file_ = false;
  bool finished_ = false;
};

// Renames the finished temporaries of several outputs into place as one step: every file is
// first written whole (finish()) and every target checked, before any is renamed; the renames
// run under an exclusive lock of each folder, so that two runs writing the same outputs at
// once leave one run's pair, never a mix. A file and its sidecar (both in `files`): the old
// sidecar is moved aside, then the file renamed, then its new sidecar, so that a signal or a
// failure at any point leaves the file with its own sidecar or without one (detectable), never
// with another run's. Throws OutputError (WriteError for a failed write or rename).
void commitTogether(const std::vector<AtomicFile*>& files);

// "" when `path` is a regular file or does not exist, else what it is ("a character device",
// "a FIFO", "a folder", "a symbolic link", "a socket", "a block device")
std::string describeNonRegularFile(const std::filesystem::path& path);

// Records `path` as an input of this run, read by `option`: no output of the run may replace
// it (checkOutputPath). Throws InputError when it is not a regular file (a FIFO would block, a
// device or a folder read as empty); a missing file is left to its reader.
void declareRunInput(const std::filesystem::path& path, const std::string& option);

// One run of a program (parseAndRun starts it): from here on no output replaces a file another
// output of the run wrote (noteRunOutput; checkOutputPath refuses it). A file written again
// under the name it was written under is the same output rewritten (a search's record after
// each rung) and is allowed.
void startRunOutputs();
// records a file this run has just written (commitTogether, a figure)
void noteRunOutput(const std::filesystem::path& path);

// throws OutputError "<option>: '<path>' is a character device; give a new file name or a
// regular file" unless describeNonRegularFile(path) is "", and when `path` names a folder
// ("x/"), is an input of this run (declareRunInput) or a file another output of the run wrote
// (startRunOutputs). A parameter file (`params_file`: a
// sidecar) may replace the run's --params: a rerun line reads the sidecar of the output it makes
// again, the file read whole before any work.
void checkOutputPath(const std::filesystem::path& path, const std::string& option,
                     bool params_file = false);

// The files one run reads and writes, checked before the run: every input a regular file (or
// missing, for its reader to say), recorded as an input of the run (declareRunInput); every
// output a regular file or a new name, and no output (or its sidecar) the same file as another
// file of the run (an input may be read twice: `compare A.csv A.csv`).
class RunFiles {
 public:
  RunFiles& addInput(const std::filesystem::path& path, const std::string& option);
  // an output; with_sidecar: its "<file>.params.toml" is one of the run's files too
  RunFiles& addOutput(const std::filesystem::path& path, const std::string& option,
                      bool with_sidecar = true);
  // throws OutputError naming the first two files that are one, or the first bad output
  void check() const;

 private:
  struct Entry {
    std::filesystem::path path;
    std::string role;  // e.g. "--out", "the sidecar of --out", "--params"
    bool output;
    bool sidecar;  // the sidecar of an output
  };
  std::vector<Entry> files_;
};

// Throws OutputError "<option>: '<path>' exists and is not a file cpgwalk wrote; give another
// name or --force to replace it" unless `path` is new or begins with `own_start` (how every file
// of that kind the program writes begins).
void refuseForeignFile(const std::filesystem::path& path, const std::string& option,
                       const std::string& own_start);

// whether `path` has the sidecar this program writes beside its outputs, naming it ("# written
// by cpgwalk", "# output: <its name>"): the file is one the program wrote
bool isOwnOutput(const std::filesystem::path& path);

// Makes sure `dir` exists (creating it) and that a file can be created in it; throws
// OutputError naming the folder. Call before a long run so that it fails early.
void ensureWritableDir(const std::filesystem::path& dir);

// "<dir>/<file>.params.toml" for "<dir>/<file>" (walk.csv -> walk.csv.params.toml)
std::filesystem::path sidecarPath(const std::filesystem::path& data_file);

// Provenance of an output: the version, the command that made it and the command that makes
// it again from its sidecar alone.
struct Provenance {
  std::string command;  // e.g. "cpgwalk cpg --duration 10 --out x.csv"
  // the command's words without --params and --set, every option with its value (given or
  // default), the program (and subcommand) first; empty: no rerun line (the file's parameters
  // are not the run's: e.g. one walk variant's trace)
  std::vector<std::string> rerun;
  size_t rerun_command_words = 1;  // words of `rerun` that name the program (and subcommand)
  // how the run ended ("completed at t = 60.000 s"), for a walk's outputs; "" none
  std::string outcome;
  // the sidecar's header: "written by", "command:", "output:", "rerun:" and "outcome:" lines;
  // with `made_with`, the header of a file that carries its own (a parameter file a run writes,
  // such as a ladder's rung), whose rerun line is that of `made_with`'s sidecar: the run that
  // makes that data file makes this one too
  std::string header(const std::filesystem::path& output,
                     const std::filesystem::path& made_with = {}) const;
  // the rerun line for `output`: `rerun` with "--params <sidecar>" after the command words
  std::string calcRerunLine(const std::filesystem::path& output) const;
  // gives option `name` the value `value` in `rerun` (a default resolved after parsing, such as
  // a file under --data-dir, so that the line names what it reads): in place when there, else
  // before option `before` (the next option CLI11 renders), else last
  void setRerunOption(const std::string& name, const std::string& value, const std::string& before);
};

// The first difference between the sidecar of a part made by another run (a shard) and the
// run that merges it: the version, the resolved parameters, then the options of the rerun line
// other than `ignored` (e.g. --shard, --merge, --jobs, --data-dir); "" when they agree.
std::string findSidecarDifference(const std::filesystem::path& part, const Params& p,
                                  const Provenance& prov, const std::vector<std::string>& ignored);

// Splits a line made by joinWords back into its words.
std::vector<std::string> splitWords(const std::string& line);

// the units of the columns of a CSV's text (its header row) by unit_of
ColumnUnits calcHeaderUnits(const std::string& csv_text, const UnitLookup& unit_of);
// the sidecar's [units] table ("" when no column has a unit)
std::string formatUnitsTable(const ColumnUnits& units);

// writes `text` as `path` and its sidecar as one pair (commitTogether), the sidecar with the
// CSV's column units if given; throws OutputError
void writeWithSidecar(const std::filesystem::path& path, const std::string& text, const Params& p,
                      const Provenance& prov, const ColumnUnits& units = {});

// The outputs of one run, each written whole to its temporary as it is added, and renamed into
// place together by commit() (commitTogether): a full disk or a failure while writing any of
// them replaces none. Throws OutputError (WriteError for a failed write).
class OutputSet {
 public:
  // text as `path` with its sidecar (the CSV's column units, if given, in its [units] table)
  void addWithSidecar(const std::filesystem::path& path, const std::string& text, const Params& p,
                      const Provenance& prov, const ColumnUnits& units = {});
  // a text file of its own (no sidecar)
  void addText(const std::filesystem::path& path, const std::string& text);
  // a file whose text `fill` writes (params_file: a parameter file, AtomicFile), and the
  // sidecar of a file
  void add(const std::filesystem::path& path, const std::function<void(std::ostream&)>& fill,
           bool params_file = false);
  void addSidecar(const std::filesystem::path& path, const Params& p, const Provenance& prov,
                  const ColumnUnits& units);
  void commit();

 private:
  std::vector<std::unique_ptr<AtomicFile>> files_;
};

// writes a whole text file atomically; throws OutputError
void writeTextFile(const std::filesystem::path& path, const std::string& text);
// ... a parameter file, which may be the run's own --params (an update in place: search_walk
// --write-params)
void writeParamFile(const std::filesystem::path& path, const std::string& text);
// reads a whole text file (util/input.hpp's readInputText, capped at kMaxInputBytes); throws
// OutputError naming it
std::string readTextFile(const std::filesystem::path& path);

// Rejoins argv as a command line for the provenance (words a shell would split or expand are
// single-quoted, so that the line can be pasted into a shell).
std::string joinCommand(int argc, char** argv);
std::string joinWords(const std::vector<std::string>& words);

// a table (io/csv_table.hpp) and its sidecar, with the units (`fallback` for those without one)
void writeTable(const CsvTable& table, const std::filesystem::path& path, const Params& p,
                const Provenance& prov, const UnitLookup& fallback = {});
// ... as one of the outputs of a run, renamed into place with the others
void addTable(OutputSet& outputs, const CsvTable& table, const std::filesystem::path& path,
              const Params& p, const Provenance& prov, const UnitLookup& fallback = {});

}  // namespace cpgwalk
