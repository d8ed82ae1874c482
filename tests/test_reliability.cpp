// Reliability: no output replaces what is not the program's, a file and its sidecar are one
// pair, temporaries never outlive the program, input and work are bounded, a CPG that diverges
// is a result, and a rerun from a sidecar alone gives the same bytes.
#include <fmt/format.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <thread>

#include "analysis/map.hpp"
#include "cli_runner.hpp"
#include "cpg/network.hpp"
#include "cpg/summary.hpp"
#include "io/input.hpp"
#include "io/output.hpp"
#include "io/temp_file.hpp"
#include "params/params.hpp"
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
}

TEST_CASE("a rerun from a sidecar alone gives the same bytes: walk, summary, cpg, exercise") {
  const fs::path d = freshDir("rerun");
  const std::string bin = CPGWALK_BINARY;
  struct Case {
    std::string args;
    std::vector<fs::path> outputs;
  };
  const std::vector<Case> cases = {
      {"walk --quiet --duration 0.2 --log-every 0.01 --set cpg.u0=4.5 --out " +
           (d / "w.csv").string() + " --summary " + (d / "w.json").string(),
       {d / "w.csv"}},
      {"cpg --duration 3 --set cpg.beta=2.4 --stepper dopri5 --out " + (d / "c.csv").string(),
       {d / "c.csv"}},
      {"exercise 1 --set cpg.u0=4.5 --reference " + (d / "e.toml").string(), {d / "e.toml"}},
  };
  for (const auto& c : cases) {
    REQUIRE(clitest::shellStatus(bin + " " + c.args + " >/dev/null 2>&1") == 0);
    for (const auto& out : c.outputs) {
      const std::string first = slurp(out);
      const std::string side = slurp(sidecarPath(out));
      const auto at = side.find("# rerun: ");
      REQUIRE(at != std::string::npos);
      std::string line = side.substr(at + 9, side.find('\n', at) - at - 9);
      // the line names the program by its name; run the one under test
      REQUIRE(line.rfind("cpgwalk ", 0) == 0);
      CHECK(line.find("--set") == std::string::npos);
      fs::remove(out);
      const std::string sidecar_copy = (d / "copy.params.toml").string();
      fs::copy_file(sidecarPath(out), sidecar_copy, fs::copy_options::overwrite_existing);
      // the rerun reads its parameters from the sidecar it is about to rewrite: use a copy
      const std::string from = sidecarPath(out).string();
      line.replace(line.find(from), from.size(), sidecar_copy);
      REQUIRE(clitest::shellStatus(bin + line.substr(7) + " >/dev/null 2>&1") == 0);
      INFO(c.args);
      CHECK(slurp(out) == first);
    }
  }
  // the walk's summary has its own sidecar, naming it
  CHECK(slurp(d / "w.json.params.toml").find("# output: w.json") != std::string::npos);
}
