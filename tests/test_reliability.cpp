// Reliability: no output replaces what is not the program's, a file and its sidecar are one
// pair, temporaries never outlive the program, input and work are bounded, a CPG that diverges
// is a result (every rerun line is run as printed by tests/rerun-as-printed.sh).
#include <fmt/format.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

#include "analysis/map.hpp"
#include "analysis/walk_maps.hpp"
#include "cli_runner.hpp"
#include "cpg/network.hpp"
#include "cpg/summary.hpp"
#include "files/output.hpp"
#include "files/temp_file.hpp"
#include "params/params.hpp"
#include "util/input.hpp"
#include "util/parallel.hpp"

using namespace cpgwalk;
namespace fs = std::filesystem;
using clitest::slurp;

namespace {

const fs::path kTmp = fs::path(CPGWALK_TEST_TMP) / "reliability";

fs::path freshDir(const std::string& name) {
  const fs::path d = kTmp / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void writeFile(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

// the files of a folder whose name holds ".tmp." or ".old." (a temporary left behind)
int countLeftovers(const fs::path& dir) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string f = e.path().filename().string();
    n += f.find(".tmp.") != std::string::npos || f.find(".old.") != std::string::npos;
  }
  return n;
}

Provenance provenanceNamed(const std::string& command) {
  Provenance p;
  p.command = command;
  return p;
}

// runs fn in a child process and returns its exit status (-signal when a signal ended it)
template <class Fn>
int runInChild(Fn fn) {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(fn());
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

// `cpgwalk ARGS` with its stderr, for the one-line message
std::string runForMessage(const std::string& args, int& status) {
  // one file per test process: ctest runs this program's test cases in parallel
  const fs::path err = kTmp / fmt::format("stderr-{}.txt", ::getpid());
  fs::create_directories(kTmp);
  status = clitest::shellStatus(std::string(CPGWALK_BINARY) + " " + args + " >/dev/null 2>" +
                                err.string());
  return slurp(err);
}

}  // namespace

TEST_CASE("an output that is a device, a FIFO, a folder or a link is refused, not replaced") {
  const fs::path d = freshDir("kinds");
  CHECK(describeNonRegularFile("/dev/null") == "a character device");
  CHECK(describeNonRegularFile(d) == "a folder");
  CHECK(describeNonRegularFile(d / "new.csv").empty());
  const fs::path fifo = d / "fifo.csv", link = d / "link.csv", file = d / "file.csv";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  writeFile(file, "x\n");
  fs::create_symlink(file, link);
  CHECK(describeNonRegularFile(fifo) == "a FIFO");
  CHECK(describeNonRegularFile(link) == "a symbolic link");
  CHECK(describeNonRegularFile(file).empty());
  CHECK_THROWS_WITH(checkOutputPath("/dev/null", "--out"),
                    "--out: '/dev/null' is a character device; give a new file name or a regular "
                    "file");
  // the command line: exit 2, one line, the device and the FIFO untouched
  int status = 0;
  const std::string m = runForMessage("cpg --duration 0.1 --out /dev/null", status);
  CHECK(status == 2);
  CHECK(m ==
        "cpgwalk: --out: '/dev/null' is a character device; give a new file name or a "
        "regular file\n");
  CHECK(runForMessage("walk --quiet --duration 0.01 --summary " + fifo.string(), status)
            .find("is a FIFO") != std::string::npos);
  CHECK(status == 2);
  struct stat st {};
  REQUIRE(::stat("/dev/null", &st) == 0);
  CHECK(S_ISCHR(st.st_mode));
  CHECK(describeNonRegularFile(fifo) == "a FIFO");
  CHECK(slurp(link) == "x\n");
  CHECK(fs::is_symlink(link));
}

TEST_CASE("two files of one run that are one file are refused before the run") {
  const fs::path d = freshDir("same");
  const fs::path a = d / "a.csv";
  RunFiles same;
  same.addOutput(a, "--out").addOutput(d / "." / "a.csv", "--summary");
  CHECK_THROWS_WITH(same.check(),
                    Catch::Contains("--summary '") && Catch::Contains("is the same file as --out"));
  // an output over another output's sidecar
  RunFiles over_sidecar;
  over_sidecar.addOutput(a, "--out").addOutput(d / "a.csv.params.toml", "--summary");
  CHECK_THROWS_WITH(over_sidecar.check(), Catch::Contains("the sidecar of --out"));
  // an output over an input, through a hard link
  writeFile(d / "answers.toml", "x = 1\n");
  fs::create_hard_link(d / "answers.toml", d / "linked.toml");
  RunFiles over_input;
  over_input.addInput(d / "answers.toml", "--check").addOutput(d / "linked.toml", "--reference");
  CHECK_THROWS_WITH(over_input.check(), Catch::Contains("--reference") &&
                                            Catch::Contains("is the same file as --check"));
  // a log and a summary of one stem: two sidecars, no clash
  RunFiles stems;
  stems.addOutput(d / "walk.csv", "--out").addOutput(d / "walk.json", "--summary");
  CHECK_NOTHROW(stems.check());
  CHECK(sidecarPath(d / "walk.csv") != sidecarPath(d / "walk.json"));
  // one input read twice (compare A.csv A.csv) is no clash
  RunFiles twice;
  twice.addInput(d / "answers.toml", "run 1").addInput(d / "answers.toml", "run 2");
  CHECK_NOTHROW(twice.check());

  // the command line: the student's answers are never overwritten
  writeFile(d / "s.toml", "period_s = 1\n");
  int status = 0;
  const std::string m = runForMessage(
      fmt::format("exercise 1 --check {0} --reference {0}", (d / "s.toml").string()), status);
  CHECK(status == 2);
  CHECK(m.find("--reference") != std::string::npos);
  runForMessage(fmt::format("exercise 1 --check {0} --template {0}", (d / "s.toml").string()),
                status);
  CHECK(status == 2);
  CHECK(slurp(d / "s.toml") == "period_s = 1\n");
  runForMessage(fmt::format("walk --quiet --duration 0.01 --out {0} --summary {0}", a.string()),
                status);
  CHECK(status == 2);
  CHECK_FALSE(fs::exists(a));
}

TEST_CASE("a file and its sidecar are one pair: concurrent writers leave one writer's pair") {
  const fs::path d = freshDir("pairs");
  const fs::path f = d / "out.csv";
  constexpr int kWriters = 4, kRounds = 40;
  std::vector<std::thread> writers;
  for (int w = 0; w < kWriters; ++w)
    writers.emplace_back([&, w] {
      Provenance prov;
      prov.command = fmt::format("writer {}", w);
      for (int r = 0; r < kRounds; ++r)
        writeWithSidecar(f, fmt::format("writer {}\n", w), defaultParams(), prov);
    });
  for (auto& t : writers) t.join();
  const std::string data = slurp(f), side = slurp(sidecarPath(f));
  REQUIRE(data.rfind("writer ", 0) == 0);
  const std::string who = data.substr(0, data.size() - 1);
  CHECK(side.find("# command: " + who + "\n") != std::string::npos);
  CHECK(countLeftovers(d) == 0);
}

TEST_CASE("a write that fails leaves the old pair as it was, no temporary, and names the cause") {
  const fs::path d = freshDir("full");
  const fs::path f = d / "out.csv";
  writeWithSidecar(f, "old\n", defaultParams(), provenanceNamed("old run"));
  const std::string old_side = slurp(sidecarPath(f));
  // a file-size limit makes the write fail as a full disk would (EFBIG instead of ENOSPC)
  const int status = runInChild([&] {
    ::signal(SIGXFSZ, SIG_IGN);
    const rlimit lim{4096, 4096};
    ::setrlimit(RLIMIT_FSIZE, &lim);
    try {
      writeWithSidecar(f, std::string(100000, 'x'), defaultParams(), provenanceNamed("new run"));
    } catch (const OutputError& e) {
      if (std::string(e.what()).find("File too large") != std::string::npos) return 7;
      std::fprintf(stderr, "%s\n", e.what());
      return 8;
    }
    return 9;
  });
  CHECK(status == 7);
  CHECK(slurp(f) == "old\n");
  CHECK(slurp(sidecarPath(f)) == old_side);
  CHECK(countLeftovers(d) == 0);
}

TEST_CASE("temporaries are removed when SIGTERM or SIGINT stops the program") {
  const fs::path d = freshDir("signals");
  for (int sig : {SIGTERM, SIGINT}) {
    const fs::path tmp = d / fmt::format("log.csv.tmp.{}", sig);
    const int status = runInChild([&] {
      installTempFileCleanup();  // the test framework has its own handlers for these signals
      TempPath t(tmp);
      writeFile(tmp, std::string(1 << 20, 'x'));
      ::raise(sig);
      return 0;  // not reached
    });
    CHECK(status == -sig);  // ended by the signal, as the shell expects
    CHECK_FALSE(fs::exists(tmp));
  }
  // in this process: a temporary is forgotten once released or removed
  const size_t before = countTempFiles();
  {
    TempPath t(d / "x.tmp.1");
    CHECK(countTempFiles() == before + 1);
  }
  CHECK(countTempFiles() == before);
}

TEST_CASE("inputs are regular files of bounded size") {
  const fs::path d = freshDir("inputs");
  CHECK_THROWS_WITH(readInputText("/dev/zero", "parameter file"),
                    "/dev/zero: is a character device, not a parameter file (give a regular file)");
  CHECK_THROWS_WITH(readInputText(d, "data file"), Catch::Contains("is a folder"));
  const fs::path fifo = d / "p.toml";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  CHECK_THROWS_WITH(readInputText(fifo, "parameter file"), Catch::Contains("is a FIFO"));
  writeFile(d / "big.toml", std::string(2000, '#'));
  CHECK_THROWS_WITH(readInputText(d / "big.toml", "parameter file", 1000),
                    Catch::Contains("is 2000 bytes; a parameter file is at most 1000 bytes"));
  CHECK_THROWS_AS(loadParams("/dev/zero"), ParamError);
  CHECK_THROWS_AS(loadParams(d.string()), ParamError);
  int status = 0;
  CHECK(runForMessage("params --params /dev/zero", status).find("/dev/zero: is a character") !=
        std::string::npos);
  CHECK(status == 2);
}

TEST_CASE("bounded work: accuracy, run length and --set text are checked") {
  Params p = defaultParams();
  CHECK_THROWS_WITH(applyOverrides(p, {"sim.integrator=rkmerson", "sim.accuracy=1e-30"}),
                    Catch::Contains("sim.accuracy"));
  CHECK_THROWS_WITH(applyOverrides(p, {"cpg.u0=4\nbeta=3"}),
                    "--set cpg.u0=4\\x0abeta=3: control character 0x0a after 'cpg.u0=4'; one "
                    "key=value per --set");
  CHECK_THROWS_WITH(applyOverrides(p, {"sim.ts=0.1", "sim.log_every=0.1", "sim.duration=0.01"}),
                    Catch::Contains("sim.duration = 0.01: must be at least one sample"));
  int status = 0;
  runForMessage("walk --quiet --duration 0.01 --set sim.ts=0.1 --set sim.log_every=0.1", status);
  CHECK(status == 2);
}

TEST_CASE("jobs run when the system refuses threads: fewer threads, the same results") {
  // an address-space limit just above what the process uses: no thread stack can be mapped
  const int status = runInChild([] {
    std::ifstream statm("/proc/self/statm");
    size_t pages = 0;
    statm >> pages;
    const rlim_t now = rlim_t(pages) * rlim_t(::sysconf(_SC_PAGESIZE));
    const rlimit lim{now + (2 << 20), now + (2 << 20)};
    ::setrlimit(RLIMIT_AS, &lim);
    try {  // the limit must refuse a thread, or this test shows nothing
      std::thread t([] {});
      t.join();
      return 6;
    } catch (const std::system_error&) {
    }
    std::vector<int> done(50, 0);
    try {
      runParallel(done.size(), 4, [&](size_t i) { done[i] = int(i) + 1; });
    } catch (...) {
      return 8;
    }
    for (size_t i = 0; i < done.size(); ++i)
      if (done[i] != int(i) + 1) return 9;
    return 7;
  });
  CHECK(status == 7);
}

TEST_CASE("a CPG whose state leaves the finite range is an outcome: diverged at t") {
  CpgParams cp = defaultParams().cpg;
  cp.tau = cp.tau_adapt = 1e-4;  // RK4 at 0.5 ms is unstable for time constants of 0.1 ms
  const CpgTrace tr = simulateCpg(cp, 2.0, 5e-4, 5e-3);
  REQUIRE(tr.diverged());
  CHECK(tr.diverged_at > 0.0);
  CHECK(tr.diverged_at < 0.5);  // it blows up within a few dozen steps (0.07 s here)
  CHECK(tr.t.size() == tr.x.size());
  for (const auto& x : tr.x)
    for (double v : x) REQUIRE(std::isfinite(v));
  const CpgSummary s = calcCpgSummary(cp, 2.0, 5e-4);
  CHECK(std::isfinite(s.diverged_at));
  CHECK_FALSE(s.oscillating);
  CHECK(formatCpgSummary(s, cp).find("diverged at t = ") != std::string::npos);
  // the adaptive stepper ends too: at the end, or where the state stops being finite (odeint
  // would go on with NaN)
  const CpgTrace ad = simulateCpg(cp, 2.0, 5e-4, 5e-3, Stepper::kDopri5);
  CHECK((ad.diverged() || ad.t.back() == Approx(2.0)));
  for (const auto& x : ad.x)
    for (double v : x) REQUIRE(std::isfinite(v));
  // the paper's CPG does not diverge
  CHECK_FALSE(simulateCpg(defaultParams().cpg, 2.0, 5e-4, 5e-3).diverged());

  // the command line: exit 3 and the reason; the log holds the finite rows only
  const fs::path out = freshDir("cpg-diverged") / "cpg.csv";
  int status = 0;
  const std::string m = runForMessage(
      "cpg --duration 2 --set cpg.tau=1e-4 --set cpg.tau_adapt=1e-4 --summary --out " +
          out.string(),
      status);
  CHECK(status == 3);
  CHECK(m.find("diverged at t = ") != std::string::npos);
  CHECK(slurp(out).find("nan") == std::string::npos);
  CHECK(slurp(out).find("inf") == std::string::npos);
}

TEST_CASE("a merge refuses parts of other parameters or options, and junk values") {
  const fs::path d = freshDir("merge");
  auto provenanceOf = [](std::vector<std::string> words) {
    Provenance p;
    p.command = "analysis_maps";
    p.rerun = std::move(words);
    return p;
  };
  const Provenance mine = provenanceOf(
      {"analysis_maps", "--duration", "20", "--map", "slope", "--merge", "a.csv", "b.csv"});
  const Params p = defaultParams();
  Params other = p;
  other.cpg.u0 = 4.0;
  writeWithSidecar(
      d / "a.csv", "cell,x\n0,1\n", p,
      provenanceOf({"analysis_maps", "--duration", "20", "--map", "slope", "--shard", "0/2"}));
  CHECK(findSidecarDifference(d / "a.csv", p, mine, getShardOptions()).empty());
  writeWithSidecar(
      d / "b.csv", "cell,x\n1,1\n", other,
      provenanceOf({"analysis_maps", "--duration", "20", "--map", "slope", "--shard", "1/2"}));
  CHECK_THAT(findSidecarDifference(d / "b.csv", p, mine, getShardOptions()),
             Catch::Contains("its parameters differ: 'u0 = 4.0' where this run has 'u0 = 5.0'"));
  writeWithSidecar(
      d / "c.csv", "cell,x\n1,1\n", p,
      provenanceOf({"analysis_maps", "--duration", "10", "--map", "slope", "--shard", "1/2"}));
  CHECK_THAT(findSidecarDifference(d / "c.csv", p, mine, getShardOptions()),
             Catch::Contains("made with the options '--duration 10 --map slope'"));
  CHECK_THAT(findSidecarDifference(d / "none.csv", p, mine, getShardOptions()),
             Catch::Contains("is missing"));
  // values: numbers, and one label per outcome code
  const std::string head = "cell,mu,outcome,outcome_code\n";
  CHECK_NOTHROW(
      validateMapValues(parseMapTable(head + "0,0.3,falls,0\n1,nan,walks,2\n", "ok"), "ok"));
  CHECK_THROWS_WITH(validateMapValues(parseMapTable(head + "0,abc,falls,0\n", "j"), "j"),
                    Catch::Contains("mu = 'abc' is not a number"));
  CHECK_THROWS_WITH(validateMapValues(parseMapTable(head + "0,1,Falls!,0\n", "j"), "j"),
                    Catch::Contains("is not a label"));
  CHECK_THROWS_WITH(validateMapValues(parseMapTable(head + "0,1,falls,0\n1,1,walks,0\n", "j"), "j"),
                    Catch::Contains("outcome = 'walks' where outcome_code 0 is 'falls'"));
  // every label one of its column's, by its code; every number decimal as the maps write them
  const MapLabels& walk_labels = getWalkMapLabels();
  CHECK_NOTHROW(validateMapValues(
      parseMapTable(head + "0,0.3,falls,0\n1,1e-3,completes,1\n2,-2.5,walks,2\n", "ok"), "ok",
      walk_labels));
  CHECK_THROWS_WITH(
      validateMapValues(parseMapTable(head + "0,1,exploded,9\n", "j"), "j", walk_labels),
      Catch::Contains("outcome_code = '9' is not a code (0 .. 2)"));
  CHECK_THROWS_WITH(
      validateMapValues(parseMapTable(head + "0,1,exploded,0\n", "j"), "j", walk_labels),
      Catch::Contains("outcome = 'exploded' where outcome_code 0 is 'falls'"));
  for (const char* junk : {"0x1p-3", "1e", "+1", "1,5", " 1", "infinity", "nan(1)"})
    CHECK_THROWS_WITH(
        validateMapValues(parseMapTable(head + "0," + junk + ",falls,0\n", "j"), "j", walk_labels),
        Catch::Contains("is not a number") || Catch::Contains("is not a row"));
}

namespace {

// the program `name` of the experiments beside cpgwalk
std::string experimentBinary(const std::string& name) {
  return (fs::path(CPGWALK_BINARY).parent_path() / "experiments" / name).string();
}

// a shell command's stderr and exit status (its stdout discarded)
std::string runShellForMessage(const std::string& cmd, int& status) {
  const fs::path err = kTmp / fmt::format("stderr-{}.txt", ::getpid());
  fs::create_directories(kTmp);
  status = clitest::shellStatus("{ " + cmd + " ; } >/dev/null 2>" + err.string());
  return slurp(err);
}

// the files of a folder other than those named
std::vector<std::string> listOthers(const fs::path& dir, const std::vector<std::string>& known) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string f = e.path().filename().string();
    if (std::find(known.begin(), known.end(), f) == known.end()) out.push_back(f);
  }
  return out;
}

// a short walk log (and its sidecar) as `out`
void writeShortWalk(const fs::path& out, const std::string& duration = "0.3") {
  REQUIRE(clitest::runCpgwalk(
              fmt::format("walk --quiet --duration {} --out {}", duration, out.string())) == 0);
}

}  // namespace

TEST_CASE("what is printed reaches standard output, or the run fails naming the cause") {
  int status = 0;
  std::string m = runShellForMessage(std::string(CPGWALK_BINARY) + " params >/dev/full", status);
  CHECK(status == 1);
  CHECK(m == "cpgwalk: standard output: write failed (No space left on device)\n");
  // the grades of a folder, printed
  const fs::path d = freshDir("stdout-grades");
  REQUIRE(clitest::runCpgwalk(fmt::format("exercise 1 --student alice --template {}",
                                          (d / "alice-1.toml").string())) == 0);
  m = runShellForMessage(fmt::format("{} exercise grade {} >/dev/full", CPGWALK_BINARY, d.string()),
                         status);
  CHECK(status == 1);
  CHECK(m.find("cpgwalk: standard output: write failed (No space left on device)\n") !=
        std::string::npos);
}

TEST_CASE("a file-size limit fails the write with its cause and leaves no temporary") {
  const fs::path d = freshDir("fsize");
  int status = 0;
  const std::string m =
      runShellForMessage(fmt::format("(ulimit -f 100; exec {} walk --quiet --duration 2 --out {})",
                                     CPGWALK_BINARY, (d / "a.csv").string()),
                         status);
  CHECK(status == 1);  // not killed by SIGXFSZ (153)
  CHECK(m.find("a.csv: write failed (File too large)") != std::string::npos);
  CHECK(std::count(m.begin(), m.end(), '\n') == 1);
  CHECK(listOthers(d, {}).empty());  // no temporary, nothing half-written
}

TEST_CASE("a temporary is a new file: an existing file of any name is never replaced") {
  const fs::path d = freshDir("exclusive");
  // the name a temporary of the first output of the process would have had by its pid and count
  const std::string cmd = fmt::format(
      "cd {} && echo PRECIOUS > a.csv.tmp.$$.0 && exec {} walk --quiet --duration 0.05 --out "
      "a.csv",
      d.string(), CPGWALK_BINARY);
  REQUIRE(clitest::shellStatus(cmd + " >/dev/null 2>&1") == 0);
  int found = 0;
  for (const auto& e : fs::directory_iterator(d))
    if (e.path().filename().string().find(".tmp.") != std::string::npos) {
      ++found;
      CHECK(slurp(e.path()) == "PRECIOUS\n");
    }
  CHECK(found == 1);
  // two temporaries of one target are two files
  TempPath a, b;
  const int fa = createTempFile(d / "x.csv", a), fb = createTempFile(d / "x.csv", b);
  CHECK(a.path() != b.path());
  CHECK(fs::exists(a.path()));
  CHECK(fs::exists(b.path()));
  ::close(fa);
  ::close(fb);
}

TEST_CASE("a signal to the program while gnuplot runs leaves no file of the figure") {
  const fs::path d = freshDir("plot-signal");
  writeShortWalk(d / "w.csv");
  const std::vector<std::string> known = {"w.csv", "w.csv.params.toml"};
  int stopped_while_drawing = 0;
  for (int round = 0; round < 8; ++round) {
    for (int sig : {SIGTERM, SIGINT}) {
      const pid_t pid = ::fork();
      if (pid == 0) {
        ::signal(SIGINT, SIG_DFL);  // a background job of a shell ignores it
        ::execl(CPGWALK_BINARY, "cpgwalk", "plot", (d / "w.csv").c_str(), "--columns",
                "q_l_hip_pitch,q_r_hip_pitch", "--out", (d / "p.png").c_str(), "--force",
                static_cast<char*>(nullptr));
        ::_exit(127);
      }
      // the signal as soon as the figure's first file appears
      bool seen = false;
      for (int i = 0; i < 20000 && !seen; ++i) {
        seen = !listOthers(d, known).empty();
        if (!seen) ::usleep(200);
      }
      ::kill(pid, sig);
      int status = 0;
      ::waitpid(pid, &status, 0);
      stopped_while_drawing += seen && WIFSIGNALED(status);
      ::usleep(300000);  // what gnuplot or a shell might still write
      const auto left = listOthers(d, known);
      INFO("left behind: " << (left.empty() ? std::string() : left.front()));
      CHECK((left.empty() || (left.size() == 1 && left[0] == "p.png")));
      fs::remove(d / "p.png");
    }
  }
  CHECK(stopped_while_drawing > 0);
}

TEST_CASE("an input that is not a regular file is refused before any work") {
  const fs::path d = freshDir("input-kinds");
  const fs::path fifo = d / "f.toml";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  fs::create_directories(d / "folder.toml");
  for (const char* extra : {"", " --student alice"})
    for (const fs::path& in : {fifo, fs::path("/dev/zero"), d / "folder.toml"}) {
      int status = 0;
      const std::string m = runShellForMessage(
          fmt::format("timeout 60 {} exercise 3 --check {}{}", CPGWALK_BINARY, in.string(), extra),
          status);
      INFO(in.string() << extra << ": " << m);
      CHECK(status == 2);  // refused, not graded as empty (1) nor blocked (124)
      CHECK(m.find("not a regular file") != std::string::npos);
      CHECK(m.find("computing") == std::string::npos);  // before any work
    }
  RunFiles f;
  f.addInput(fifo, "--walk");
  CHECK_THROWS_WITH(f.check(), "--walk: '" + fifo.string() +
                                   "' is a FIFO, not a regular file; give a regular file");
}

TEST_CASE(
    "no output replaces an input of its run, or a file of answers the program did not write") {
  const fs::path d = freshDir("own-inputs");
  int status = 0;
  // a figure's CSV over the walk it is drawn from
  writeShortWalk(d / "fig10-hip-angles.csv");
  const std::string walk = slurp(d / "fig10-hip-angles.csv");
  std::string m = runShellForMessage(
      fmt::format("cd {} && {} --figure 10 --walk fig10-hip-angles.csv --data-dir . --fig-dir .",
                  d.string(), experimentBinary("paper_figures")),
      status);
  CHECK(status == 2);
  CHECK(m.find("is the same file as --walk 'fig10-hip-angles.csv', an input of this run") !=
        std::string::npos);
  CHECK(slurp(d / "fig10-hip-angles.csv") == walk);

  // the grades over an answer file of the folder graded
  const fs::path g = d / "g3";
  fs::create_directories(g);
  const std::string answers = "student = \"bob\"\nexercise = 1\nperiod_s = 0.8\n";
  writeFile(g / "bob-3.toml", answers);
  m = runForMessage(
      fmt::format("exercise grade {} --out {}", g.string(), (g / "bob-3.toml").string()), status);
  CHECK(status == 2);
  CHECK(slurp(g / "bob-3.toml") == answers);

  // a student's parameter file over the parameters read
  const fs::path params = d / "P.toml";
  REQUIRE(clitest::runCpgwalk("params --out " + params.string()) == 0);
  const std::string params_text = slurp(params);
  m = runForMessage(
      fmt::format("exercise 3 --params {0} --student alice --params-out {0}", params.string()),
      status);
  CHECK(status == 2);
  CHECK(m.find("an input of this run") != std::string::npos);
  CHECK(slurp(params) == params_text);

  // a filled-in answer file under any output of the exercise
  const fs::path filled = d / "alice-1.toml";
  writeFile(filled, answers);
  for (const char* option : {"--solutions", "--reference", "--params-out", "--template"}) {
    m = runForMessage(fmt::format("exercise 1 --student alice {} {}", option, filled.string()),
                      status);
    INFO(option << ": " << m);
    CHECK(status == 2);
    CHECK(m.find("holds answers") != std::string::npos);
    CHECK(slurp(filled) == answers);
  }
  // the program's own outputs are replaced: a reference and a parameter file written again
  for (const char* option : {"--reference", "--params-out"})
    for (int i = 0; i < 2; ++i)
      CHECK(clitest::runCpgwalk(
                fmt::format("exercise 1 --student alice {} {}", option,
                            (d / (std::string("own") + option + ".toml")).string())) == 0);

  // a page over a file that is not one
  writeFile(d / "notes.html", "my notes\n");
  m = runForMessage("lab --out " + (d / "notes.html").string(), status);
  CHECK(status == 2);
  CHECK(m.find("is not a file cpgwalk wrote") != std::string::npos);
  CHECK(slurp(d / "notes.html") == "my notes\n");
}

TEST_CASE("a sidecar that became something else at commit replaces nothing") {
  const fs::path d = freshDir("commit-kinds");
  const fs::path f = d / "a.csv";
  writeWithSidecar(f, "old\n", defaultParams(), provenanceNamed("old run"));
  OutputSet out;
  out.addWithSidecar(f, "new\n", defaultParams(), provenanceNamed("new run"));
  // the sidecar replaced by a link to another file meanwhile
  writeFile(d / "elsewhere.toml", "x = 1\n");
  fs::remove(sidecarPath(f));
  fs::create_symlink(d / "elsewhere.toml", sidecarPath(f));
  CHECK_THROWS_WITH(out.commit(), Catch::Contains("is a symbolic link"));
  CHECK(slurp(f) == "old\n");
  CHECK(fs::is_symlink(sidecarPath(f)));
  CHECK(slurp(d / "elsewhere.toml") == "x = 1\n");
}

TEST_CASE("a walk whose outputs do not all fit replaces none of them") {
  const fs::path d = freshDir("walk-fits");
  const std::string outputs =
      fmt::format("--out {} --summary {} --samples {}", (d / "a.csv").string(),
                  (d / "a.json").string(), (d / "s.csv").string());
  REQUIRE(clitest::runCpgwalk("walk --quiet --duration 0.02 " + outputs) == 0);
  const std::string log = slurp(d / "a.csv"), summary = slurp(d / "a.json");
  // the log (a row every 5 ms) fits the limit, the gait record (every 0.5 ms sample) does not
  int status = 0;
  const std::string m = runShellForMessage(
      fmt::format("(ulimit -f 200; exec {} walk --quiet --duration 1 --log-every 0.05 {})",
                  CPGWALK_BINARY, outputs),
      status);
  CHECK(status == 1);
  CHECK(m.find("s.csv: write failed (File too large)") != std::string::npos);
  CHECK(slurp(d / "a.csv") == log);
  CHECK(slurp(d / "a.json") == summary);
  CHECK(countLeftovers(d) == 0);
}

TEST_CASE("a file and its sidecar never disagree when a signal stops the renames") {
  // strace delays the first rename's return; the signal comes while the program waits there
  if (clitest::shellStatus("strace -o /dev/null -f true >/dev/null 2>&1") != 0) {
    WARN("strace cannot trace here: the stopped commit is not checked");
    return;
  }
  const fs::path d = freshDir("signal-pair");
  const fs::path a = d / "a.csv";
  REQUIRE(clitest::runCpgwalk("walk --quiet --duration 0.1 --out " + a.string()) == 0);
  const std::string old_log = slurp(a);
  // the shell writes its process id and becomes the program: the signal goes to it alone
  const fs::path pid_file = d / "pid";
  const int status = clitest::shellStatus(fmt::format(
      "strace -o /dev/null -e inject=rename:delay_exit=3000000:when=1 sh -c 'echo $$ > {}; exec "
      "{} walk --quiet --duration 0.2 --log-every 0.01 --out {}' & sleep 2; kill -TERM $(cat {}); "
      "wait",
      pid_file.string(), CPGWALK_BINARY, a.string(), pid_file.string()));
  fs::remove(pid_file);
  INFO("strace's status " << status);
  const bool old_pair = slurp(a) == old_log;
  if (fs::exists(sidecarPath(a))) {
    // the sidecar there is the log's own: its run's log interval
    const bool new_side = slurp(sidecarPath(a)).find("log_every = 0.01 ") != std::string::npos;
    CHECK(new_side == !old_pair);
  }
  CHECK(countLeftovers(d) == 0);
}

TEST_CASE("an error is one line: control characters escaped, long values cut, the cause named") {
  int status = 0;
  std::string m = runForMessage("params --set 'cpg.adaptation_input=\"y\\nx\"'", status);
  CHECK(status == 2);
  CHECK(std::count(m.begin(), m.end(), '\n') == 1);
  CHECK(m.find("\\x0a") != std::string::npos);
  m = runForMessage("exercise 1 --student \"$(printf 'nl\\nz')\"", status);
  CHECK(status == 2);
  CHECK(std::count(m.begin(), m.end(), '\n') == 1);
  m = runForMessage("exercise 1 --student " + std::string(100000, 'x'), status);
  CHECK(status == 2);
  CHECK(m.size() < 1000);
  CHECK(m.find("... (100000 characters)") != std::string::npos);
  CHECK(formatOneLine("a\tb " + std::string(300, 'y')) ==
        "a\\x09b " + std::string(200, 'y') + "... (300 characters)");
  // an output named as a folder, or not named
  const fs::path d = freshDir("out-names");
  m = runForMessage("walk --quiet --duration 0.01 --out " + (d / "x/").string(), status);
  CHECK(status == 2);
  CHECK(m.find("names a folder") != std::string::npos);
  CHECK_FALSE(fs::exists(d / "x"));
  m = runForMessage("walk --quiet --duration 0.01 --out ''", status);
  CHECK(status == 2);
  CHECK(m == "cpgwalk: --out: an empty value; give one\n");
}

TEST_CASE("a map where every cell falls is a result: its figure says so") {
  const fs::path d = freshDir("map-all-fall");
  int status = 0;
  const std::string m = runShellForMessage(
      fmt::format(
          "{} --map friction --quick --set init.hip_pitch_deg=30 --data-dir {} --fig-dir {}",
          experimentBinary("analysis_maps"), d.string(), d.string()),
      status);
  INFO(m);
  CHECK(status == 0);
  CHECK(m.find("gnuplot") == std::string::npos);
  // every cell fell: each row's outcome
  std::istringstream csv(slurp(d / "friction.csv"));
  std::string line;
  std::getline(csv, line);
  int rows = 0;
  for (; std::getline(csv, line); ++rows) CHECK(line.find(",falls,0,") != std::string::npos);
  CHECK(rows > 0);
  CHECK(fs::file_size(d / "analysis-friction.png") > 1000);
  CHECK(fs::exists(d / "friction.md"));
}

TEST_CASE("a map whose figure cannot be drawn replaces none of its files") {
  const fs::path d = freshDir("map-no-figure");
  const std::string run = fmt::format("{} --map friction --quick --data-dir {} --fig-dir {}",
                                      experimentBinary("analysis_maps"), d.string(), d.string());
  REQUIRE(clitest::shellStatus(run + " >/dev/null 2>&1") == 0);
  const std::string csv = slurp(d / "friction.csv"), md = slurp(d / "friction.md"),
                    side = slurp(d / "friction.csv.params.toml");
  // another map, and no gnuplot to draw it
  int status = 0;
  const std::string m =
      runShellForMessage("PATH=/nonexistent " + run + " --set init.hip_pitch_deg=30", status);
  CHECK(status == 1);
  CHECK(m.find("cannot run gnuplot (No such file or directory)") != std::string::npos);
  CHECK(slurp(d / "friction.csv") == csv);
  CHECK(slurp(d / "friction.md") == md);
  CHECK(slurp(d / "friction.csv.params.toml") == side);
  CHECK(countLeftovers(d) == 0);
}

TEST_CASE("no output of a run replaces a file another output of the run wrote") {
  const fs::path d = freshDir("written-once");
  const fs::path f = d / "a.csv";
  const int status = runInChild([&] {
    startRunOutputs();  // as every program's run (parseAndRun)
    writeWithSidecar(f, "first\n", defaultParams(), provenanceNamed("one run"));
    try {
      writeTextFile(d / "." / "a.csv", "second\n");
    } catch (const OutputError& e) {
      return std::string(e.what()).find("which another output of this run wrote") !=
                     std::string::npos
                 ? 7
                 : 8;
    }
    return 9;
  });
  CHECK(status == 7);
  CHECK(slurp(f) == "first\n");
  // one output rewritten under its own name (a record updated as a run goes on) is allowed
  const int again = runInChild([&] {
    startRunOutputs();
    writeWithSidecar(f, "first\n", defaultParams(), provenanceNamed("one run"));
    writeWithSidecar(f, "again\n", defaultParams(), provenanceNamed("one run"));
    return 7;
  });
  CHECK(again == 7);
  CHECK(slurp(f) == "again\n");
  // a file of another run is replaced as before
  writeTextFile(f, "third\n");
  CHECK(slurp(f) == "third\n");
}
