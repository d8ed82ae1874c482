# cpgwalk: `make figures` (the main job) and `make test`. Both install missing Debian packages
# first when run as root (`make deps`), so that either is a fresh machine's first command; every
# other target only checks them and, when some are missing, prints the exact apt-get line and
# fails (a missing optional package of OPTIONAL_PACKAGES is only reported).
#
#   make deps      check / install the Debian packages (installs only as root)
#   make build     configure and build into build/ (main program: build/cpgwalk)
#   make test      the Catch2 tests and a short run of every experiment (ctest)
#   make test-sanitize   the tests not labelled slow, built with ASan + UBSan in build/sanitize
#   make figures   run the experiments: data/ (CSV + CSV.params.toml) and figures/ (PDF + PNG)
#   make analysis  beyond the paper: stability and robustness maps (data/analysis/)
#   make analysis-figures   the maps' figures again from their committed CSVs (seconds)
#   make ladder    the faithfulness ladder: every claim from the printed values to the planted
#                  walk, and over populations of walks (results committed)
#   make python    the Python module into build/python (PYTHONPATH=build/python python3)
#   make lessons   the student notebooks of src/python/notebooks again from their solutions
#   make bench     speed benchmarks (with both Simbodies once the source build exists)
#   make simbody-release   optional: Simbody from Debian's source with -DNDEBUG, static, with
#                  the walk's profile (PGO), link-time optimisation and x86-64-v3 where the CPU
#                  has it (no FMA contraction: the same bytes), and the project built against
#                  it in build/release-simbody; make search, ladder and analysis then use it
#   make timings   the last measured time of each long target into README's table
#   make clean     remove build/
#
# SIMBODY=release makes test, figures and bench use that source build (they build it first if
# needed); the default SIMBODY=package uses Debian's libsimbody-dev. The figures' bytes are the
# same with both; single walks may differ in the last digits (README, Speed).

SIMBODY ?= package
SIMBODY_SRC_BUILD := build/simbody-release
SIMBODY_PREFIX    := $(SIMBODY_SRC_BUILD)/install
SIMBODY_OPT       ?= -O3
ifeq ($(SIMBODY),release)
BUILD   ?= build/release-simbody
CMAKE_SIMBODY := -DCPGWALK_SIMBODY_DIR=$(CURDIR)/$(SIMBODY_PREFIX)
SIMBODY_DEP   := $(SIMBODY_PREFIX)/FLAGS
SIMBODY_SAYS  := the source-built Simbody of make simbody-release ($(SIMBODY_PREFIX), $(BUILD))
else ifeq ($(SIMBODY),package)
BUILD   ?= build
SIMBODY_SAYS  := Debian's Simbody (libsimbody-dev, $(BUILD))
else
$(error SIMBODY=$(SIMBODY): allowed values are package and release)
endif
# the long runs (make search, ladder, analysis) take the source build when it is there and
# SIMBODY is not given: in less time (the last digits of a walk may differ: README, Speed)
ifeq ($(origin SIMBODY)$(wildcard $(SIMBODY_PREFIX)/FLAGS),file$(SIMBODY_PREFIX)/FLAGS)
LONG_SIMBODY := release
else
LONG_SIMBODY := $(SIMBODY)
endif
JOBS    ?= 2
# the long targets append their wall time here (tools/timed.sh), whatever the build folder;
# `make timings` puts the last of each into data/timings.csv and README's table "How long
# things take". Only the package build's targets are timed (SIMBODY=release's would mix two
# programs in one row), the source build of Simbody itself, and the long runs (TIMED_LONG).
TIMINGS := $(CURDIR)/build/timings.csv
TIMED    = tools/timed.sh $(if $(filter package,$(SIMBODY)),$(TIMINGS),/dev/null)
# the long runs are timed with either Simbody, the row saying which
TIMED_LONG = TIMED_NOTE="$(if $(filter release,$(SIMBODY)), (source-built Simbody))" tools/timed.sh $(TIMINGS)
# the build says nothing of the folders it enters
MAKEFLAGS += --no-print-directory
EXP     := $(BUILD)/experiments
PARAMS  := data/params/paper.toml
RUN_EXP  = $< --params $(PARAMS) --data-dir data --fig-dir figures

PACKAGES := cmake make g++ git libsimbody-dev libeigen3-dev libboost-dev \
            libboost-iostreams-dev libboost-filesystem-dev libboost-system-dev \
            libgnuplot-iostream-dev gnuplot-nox catch2 libtomlplusplus-dev libcli11-dev \
            libfmt-dev nlohmann-json3-dev fonts-dejavu-core libjs-three
# the Python module and its lessons (src/python): pybind11 for Debian's python3, numpy, and the
# notebooks' execution (nbclient, nbformat, ipykernel) and plots (matplotlib)
PACKAGES += pybind11-dev python3-dev python3-numpy python3-nbclient python3-nbformat \
            python3-ipykernel python3-matplotlib
# optional, the courseware's: installed by `make deps`, reported but not required by every other
# target (the build and the tests skip what needs them): emscripten compiles the CPG lab
# (`cpgwalk lab`), chromium opens the view's and the lab's pages in the tests (test_view,
# test_lab)
OPTIONAL_PACKAGES := emscripten chromium

WALK    := data/walk.csv
PAPER_FIG = $(EXP)/paper_figures --params $(PARAMS) --walk $(WALK) --data-dir data --fig-dir figures

# The lists the build writes from the programs themselves (experiments/lists.cmake): the figures
# of `paper_figures --list` (PAPER_FIGURE_IDS, each one's PAPER_FIGURE_OUTPUT.<id>, and
# PAPER_FIGURE_WALK: those drawn from the main walk) and the maps of `analysis_maps --list`
# (ANALYSIS_MAPS). The targets that use them run in a second make, after the build.
LISTS := $(BUILD)/generated/lists.mk
-include $(LISTS)
ifneq ($(filter figure-files figure-outputs analysis-maps analysis-redraw,$(MAKECMDGOALS)),)
ifeq ($(wildcard $(LISTS)),)
$(error $(LISTS) is missing: make build writes it)
endif
endif

# the figures of `paper_figures --list` (the paper's, numbered as in the paper, the footfalls and
# the animation), then the package's own
FIGURES := $(foreach f,$(PAPER_FIGURE_IDS),$(PAPER_FIGURE_OUTPUT.$(f))) \
           figures/cpg-time-constants.png \
           figures/cpg-oscillation-region.png \
           figures/cpg-period-amplitude.png \
           figures/walk-variants.png
N := $(words $(FIGURES))
# a figure's place in FIGURES, for the progress lines: $(call place,figures/x.png)
place = $(firstword $(foreach i,$(shell seq $(N)),$(if $(filter $(1),$(word $(i),$(FIGURES))),$(i))))

.PHONY: python lessons
# the module is part of the build (CMakeLists.txt: where Debian's pybind11 is); this says how to
# import it, and opens the lessons when jupyter-notebook is installed
python: build
	@echo "python: the module is in $(BUILD)/python: PYTHONPATH=$(BUILD)/python /usr/bin/python3 -c 'import cpgwalk'"
	@echo "python: the lessons: PYTHONPATH=$(CURDIR)/$(BUILD)/python jupyter notebook src/python/notebooks"

LESSONS := $(wildcard src/python/notebooks/*.solutions.ipynb)
lessons: python
	@for s in $(LESSONS); do \
	  PYTHONPATH=$(BUILD)/python /usr/bin/python3 -m cpgwalk.lesson $$s $${s%.solutions.ipynb}.ipynb && \
	  echo "lessons: $${s%.solutions.ipynb}.ipynb"; done

.PHONY: all deps check-deps build test test-sanitize figures figure-files figure-outputs search \
        bench simbody-release clean solutions analysis analysis-run analysis-maps \
        analysis-figures analysis-redraw ladder timings

all: build

# the shell's $missing: the packages of PACKAGES that are not installed, $optional: those of
# OPTIONAL_PACKAGES; $apt_line: the command that installs both
FIND_MISSING = missing=""; optional=""; \
	for p in $(PACKAGES) $(OPTIONAL_PACKAGES); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" && continue; \
	  case " $(OPTIONAL_PACKAGES) " in *" $$p "*) optional="$$optional $$p";; *) missing="$$missing $$p";; esac; \
	done; \
	if [ "$$(id -u)" = 0 ]; then apt_line="apt-get install -y$$missing$$optional"; \
	else apt_line="sudo apt-get install -y$$missing$$optional"; fi

# the only target that installs packages (as root; `make figures` and `make test` run it first)
deps:
	@$(FIND_MISSING); \
	if [ -z "$$missing$$optional" ]; then \
	  echo "deps: all $(words $(PACKAGES) $(OPTIONAL_PACKAGES)) Debian packages are installed"; \
	elif [ "$$(id -u)" = 0 ]; then \
	  echo "deps: installing$$missing$$optional"; \
	  apt-get update -q && DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends $$missing $$optional; \
	elif [ -n "$$missing" ]; then \
	  echo "deps: missing Debian packages: run $$apt_line" >&2; \
	  exit 1; \
	else \
	  echo "deps: optional packages not installed:$$optional (run $$apt_line)"; \
	fi

# make build and every target on it: the packages checked, never installed
check-deps:
	@$(FIND_MISSING); \
	if [ -n "$$missing" ]; then \
	  echo "deps: missing Debian packages: run $$apt_line (or make deps as root)" >&2; \
	  exit 1; \
	fi; \
	if [ -n "$$optional" ]; then \
	  echo "deps: optional packages not installed:$$optional (the build skips the CPG lab; make deps installs them)"; \
	fi

$(BUILD)/Makefile: CMakeLists.txt $(SIMBODY_DEP)
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_SIMBODY)

# Debian's source of the installed libsimbody-dev, fetched with a private apt state (the
# machine's apt configuration is left as it is), libraries only, $(SIMBODY_OPT) -DNDEBUG, built
# twice around a profile of the walk (tools/simbody-release.sh says how)
$(SIMBODY_PREFIX)/FLAGS: tools/simbody-release.sh
	tools/timed.sh $(TIMINGS) simbody-release 0 tools/simbody-release.sh $(SIMBODY_SRC_BUILD) $(SIMBODY_OPT)

simbody-release: check-deps
	@$(MAKE) --no-print-directory build SIMBODY=release

# (a build from nothing is timed)
build: check-deps $(BUILD)/Makefile
	@if [ -x $(BUILD)/cpgwalk ]; then cmake --build $(BUILD) -j$(JOBS); \
	else $(TIMED) build 0 cmake --build $(BUILD) -j$(JOBS); fi

# (the packages first, as make figures: the first command on a fresh machine)
test: deps
	@$(MAKE) --no-print-directory build
	@cd $(BUILD) && $(CURDIR)/$(TIMED) test 30 ctest -j$(JOBS) --output-on-failure

# The tests not labelled slow (tests/CMakeLists.txt, experiments/CMakeLists.txt), built with
# AddressSanitizer and UndefinedBehaviorSanitizer (-DCPGWALK_SANITIZE=ON) in their own folder.
# AddressSanitizer's and LeakSanitizer's reports (of a test, of a program a test runs, of the
# build's own runs) go to files in $(SANITIZE_LOGS), and any such file fails the run, even where
# a test expected its program to fail; an undefined behaviour stops its program (on stderr).
# log_path is given to both: with GCC 12 the combined runtime takes UBSAN_OPTIONS' for ASan.
SANITIZE_BUILD ?= $(BUILD)/sanitize
SANITIZE_LOGS = $(abspath $(SANITIZE_BUILD))/sanitizer-logs
SANITIZER_ENV = ASAN_OPTIONS=log_path=$(SANITIZE_LOGS)/report:detect_leaks=1 \
                UBSAN_OPTIONS=log_path=$(SANITIZE_LOGS)/report:print_stacktrace=1:halt_on_error=1
$(SANITIZE_BUILD)/Makefile: CMakeLists.txt $(SIMBODY_DEP)
	cmake -S . -B $(SANITIZE_BUILD) -DCMAKE_BUILD_TYPE=Release -DCPGWALK_SANITIZE=ON $(CMAKE_SIMBODY)

test-sanitize: check-deps $(SANITIZE_BUILD)/Makefile
	@rm -rf $(SANITIZE_LOGS) && mkdir -p $(SANITIZE_LOGS)
	$(SANITIZER_ENV) cmake --build $(SANITIZE_BUILD) -j$(JOBS)
	cd $(SANITIZE_BUILD) && $(SANITIZER_ENV) $(CURDIR)/$(TIMED) test-sanitize 30 \
	  ctest -j$(JOBS) --output-on-failure -LE slow; \
	status=$$?; \
	if [ -n "$$(ls -A $(SANITIZE_LOGS))" ]; then \
	  cat $(SANITIZE_LOGS)/*; \
	  echo "test-sanitize: sanitizer reports in $(SANITIZE_LOGS)/" >&2; exit 1; \
	fi; exit $$status

# what make figures made, with checksums: a later `make figures` regenerates any of these files
# that was changed by hand (an exercise or an experiment run with the default output folders)
OUTPUTS_STAMP := $(BUILD)/figures.sha256
OUTPUTS = $(FIGURES) $(WALK) paper/claims.md paper/report.md paper/solutions.md

figures: deps
	@$(MAKE) --no-print-directory build
	@if [ -f $(OUTPUTS_STAMP) ]; then \
	  sha256sum -c $(OUTPUTS_STAMP) 2>/dev/null | sed -n 's/: FAILED.*$$//p' | while read -r f; do \
	    echo "figures: $$f differs from what make figures made: regenerating it"; rm -f "$$f"; \
	  done; \
	fi
	@$(TIMED) figures 60 $(MAKE) --no-print-directory figure-outputs

# (the second make of `make figures`, which has the build's lists)
figure-outputs: figure-files paper/claims.md paper/solutions.md
	@sha256sum $(OUTPUTS) > $(OUTPUTS_STAMP)
	@echo "figures: $(words $(filter %.png,$(FIGURES))) figures (PDF + PNG) and $(words $(filter %.gif,$(FIGURES))) animation in figures/, their data in data/"

figure-files: $(FIGURES)

# the main walk: simulated once, read by figures 5-13 and the animation
$(WALK): $(BUILD)/cpgwalk $(PARAMS)
	@echo "==> the main walk (60 s from standing; figures 5-13 read it)"
	$(BUILD)/cpgwalk walk --params $(PARAMS) --duration 60 --out $(WALK) --summary data/walk-summary.json \
	  --samples data/walk-samples.csv

# one rule per figure of `paper_figures --list`: $(1) its id (the main walk an input of those
# drawn from it)
define paper_figure
$(PAPER_FIGURE_OUTPUT.$(1)): $(EXP)/paper_figures $(PARAMS) \
                             $(if $(filter $(1),$(PAPER_FIGURE_WALK)),$(WALK))
	@echo "==> [$$(call place,$$@)/$(N)] figure $(1): $$(basename $$(notdir $$@))"
	@$(PAPER_FIG) --figure $(1)
endef
$(foreach f,$(PAPER_FIGURE_IDS),$(eval $(call paper_figure,$(f))))

figures/cpg-time-constants.png: $(EXP)/cpg_time_constants $(PARAMS)
	@echo "==> [$(call place,$@)/$(N)] CPG under both readings of the time constants"
	@$(RUN_EXP)

figures/cpg-oscillation-region.png: $(EXP)/cpg_oscillation_region $(PARAMS)
	@echo "==> [$(call place,$@)/$(N)] oscillation region of one NO"
	@$(RUN_EXP)

figures/cpg-period-amplitude.png: $(EXP)/cpg_period_amplitude $(PARAMS)
	@echo "==> [$(call place,$@)/$(N)] period and amplitude sweeps"
	@$(RUN_EXP)

figures/walk-variants.png: $(EXP)/walk_variants $(PARAMS)
	@echo "==> [$(call place,$@)/$(N)] the walk under other readings and ablations"
	@$(RUN_EXP)

# the verdicts: every claim checked against the data; rewrites README's verdict table
# (with the faithfulness ladder's claims as `make ladder` left them: committed)
LADDER_CLAIMS := data/claims-ladder.csv data/claims-population.csv $(wildcard data/ladder/ladder-rungs.csv data/ladder/leave-one-out.csv)
CLAIM_MAPS := $(wildcard data/analysis/*.csv)
# C9's sweep of CPG demand with and without the paper's joint limits (about a minute)
data/limit-sweep.csv: $(EXP)/limit_sweep $(PARAMS)
	@echo "==> C9's sweep: walks with and without the paper's joint limits"
	@$(EXP)/limit_sweep --params $(PARAMS) --data-dir data --fig-dir figures

paper/claims.md: $(EXP)/claims $(PARAMS) $(WALK) figures/walk-variants.png figures/cpg-time-constants.png $(LADDER_CLAIMS) $(CLAIM_MAPS) data/limit-sweep.csv
	@echo "==> the claims: paper/claims.md, paper/report.md, README's verdict table"
	@$(EXP)/claims --params $(PARAMS) --walk $(WALK) --walk-summary data/walk-summary.json \
	  --walk-samples data/walk-samples.csv \
	  --variants data/walk-variants.json --cpg-summary data/cpg-time-constants-summary.csv \
	  --ladder data/claims-ladder.csv --population data/claims-population.csv --ladder-search data/ladder \
	  --maps data/analysis --limit-sweep data/limit-sweep.csv \
	  --report-dir paper --readme README.md --data-dir data --fig-dir figures

# the exercises' worked solutions, computed from the parameter file
paper/solutions.md: $(BUILD)/cpgwalk $(PARAMS)
	@echo "==> the exercises' worked solutions: paper/solutions.md"
	@$(TIMED) solutions 0 $(BUILD)/cpgwalk exercise all --params $(PARAMS) --solutions $@
solutions: build paper/solutions.md

# a student's self-check: `make exercise-3` checks run/exercise-3.toml (or ANSWERS=file),
# REVEAL=1 adds the accepted ranges (for the lecturer); `cpgwalk exercise 3 --template
# run/exercise-3.toml` writes the file to fill in. Only the program is brought up to date
# (cmake --build --target cpgwalk: a fraction of a second when it is); the build's lines go to a
# log, shown only when the build fails.
# ANSWERS relative to the folder make was called from: with `make -C REPO exercise-3
# ANSWERS=mine.toml` from another folder, that folder's mine.toml ($PWD is the caller's)
answers_file = $(if $(ANSWERS),$(if $(filter /%,$(ANSWERS)),$(ANSWERS),$(or $(PWD),$(CURDIR))/$(ANSWERS)),run/exercise-$(1).toml)
exercise-%: check-deps $(BUILD)/Makefile
	@log=$(BUILD)/exercise-build.log; \
	if [ ! -x $(BUILD)/cpgwalk ]; then echo "exercise-$*: building the program first (log: $$log)"; fi; \
	cmake --build $(BUILD) -j$(JOBS) --target cpgwalk >$$log 2>&1 || { cat $$log; echo "exercise-$*: the build failed" >&2; exit 1; }
	@$(BUILD)/cpgwalk exercise $* --params $(PARAMS) --check $(call answers_file,$*) \
	  $(if $(REVEAL),--reveal)

# beyond the paper: the limit cycle's stability and the basin and robustness maps,
# sized for a 2-core machine; not part of `make figures`. Writes
# data/analysis/ (CSV + CSV.params.toml + a markdown fragment per map), figures/analysis-*, and
# the analysis section of paper/report.md, then updates make figures' checksum of the report.
ANALYSIS_DIR := data/analysis
MAPS = $(EXP)/analysis_maps --params $(PARAMS) --data-dir $(ANALYSIS_DIR) --fig-dir figures
# a map's options here (a map not named runs with the program's defaults: 20 s walks)
MAP_OPTIONS.push := --converge 6
MAP_OPTIONS.u0-kh := --duration 15
MAP_OPTIONS.tau-beta := --duration 15
MAP_OPTIONS.kh-kk := --duration 15
ifneq ($(LONG_SIMBODY),$(SIMBODY))
analysis search ladder:
	@echo "$@: with the source-built Simbody of make simbody-release ($(SIMBODY_PREFIX)): faster (a walk's last digits may differ); SIMBODY=package runs Debian's"
	@$(MAKE) --no-print-directory $@ SIMBODY=$(LONG_SIMBODY)
else
analysis: build
	@echo "analysis: with $(SIMBODY_SAYS)"
	@$(TIMED_LONG) analysis 0 $(MAKE) --no-print-directory analysis-run
analysis-run:
	@echo "==> stability of the limit cycle (Poincare map, Floquet multipliers)"
	@$(EXP)/stability --params $(PARAMS) --data-dir $(ANALYSIS_DIR) --fig-dir figures
	@$(MAKE) --no-print-directory analysis-maps
	@$(MAPS) --report paper/report.md --readme README.md
	@if [ -f $(OUTPUTS_STAMP) ]; then \
	  grep -v '  paper/report.md$$' $(OUTPUTS_STAMP) > $(OUTPUTS_STAMP).tmp; \
	  sha256sum paper/report.md >> $(OUTPUTS_STAMP).tmp; mv $(OUTPUTS_STAMP).tmp $(OUTPUTS_STAMP); \
	fi
	@echo "analysis: data in $(ANALYSIS_DIR)/, figures/analysis-*, section of paper/report.md"

# every map of `analysis_maps --list`, in its order (the second make of `make analysis`)
define run_map
	@echo "==> map: $(1)"
	@$(MAPS) --map $(1) $(MAP_OPTIONS.$(1))

endef
analysis-maps:
	$(foreach m,$(ANALYSIS_MAPS),$(call run_map,$(m)))

# the maps' figures drawn again from the committed CSVs (data/analysis/<map>.csv) without running
# a map (seconds): after a change of how a map is drawn. Writes figures/analysis-<map>.* only.
define redraw_map
	@echo "==> figure of map: $(1)"
	@$(MAPS) --map $(1) --redraw $(MAP_OPTIONS.$(1))

endef
analysis-figures: build
	@$(MAKE) --no-print-directory analysis-redraw
analysis-redraw:
	$(foreach m,$(ANALYSIS_MAPS),$(call redraw_map,$(m)))

# the seeded search behind the chosen values of data/params/paper.toml (minutes; not part of
# `make figures`: its result is already in the parameter file)
search: build
	@echo "search: with $(SIMBODY_SAYS)"
	$(TIMED_LONG) search 0 $(EXP)/search_walk --params $(PARAMS) --data-dir data --fig-dir figures --write-params $(PARAMS)

# The faithfulness ladder (data/params/ladder.toml): the global search of every rung (a Latin
# hypercube, then CMA-ES from independent starts; data/params/ladder/, data/ladder/,
# figures/ladder-search.png), the leave-one-out searches from the package's walk
# (data/ladder/leave-one-out*.csv), then every claim at every rung and over each rung's
# population of walks (data/claims-ladder.csv, data/claims-population.csv), then make figures,
# which puts the claims x rungs table into paper/claims.md and README. Not part of `make figures`
# (its results are committed). Resumable: a search whose record is there replays it (no walk)
# and searches on (`ladder --resume`); LADDER_FRESH=1 starts again. The judgement can be split
# over machines: `ladder_claims --shard i/n` on each, then `--merge` of the parts.
LADDER_RESUME = $(if $(LADDER_FRESH),,$(if $(wildcard $(1)),--resume))
ladder: build
	@echo "ladder: with $(SIMBODY_SAYS)"
	@echo "==> the ladder's search: data/params/ladder/, data/ladder/"
	$(TIMED_LONG) ladder-search 0 $(EXP)/ladder --params $(PARAMS) --data-dir data --fig-dir figures $(call LADDER_RESUME,data/ladder/ladder-search.csv)
	@echo "==> leave-one-out from the package's walk: data/ladder/leave-one-out.csv"
	$(TIMED_LONG) ladder-leave-one-out 0 $(EXP)/ladder --leave-one-out --params $(PARAMS) --data-dir data --fig-dir figures $(call LADDER_RESUME,data/ladder/leave-one-out-search.csv)
	@echo "==> every claim at every rung and over the populations"
	$(TIMED_LONG) ladder-claims 0 $(EXP)/ladder_claims --params $(PARAMS) --data-dir data --fig-dir figures
	@$(MAKE) --no-print-directory figures
endif

# the speed of both builds (the source build's once it is there), then README's speed table
# from their last rows in build/bench.csv (tools/bench-table.sh, data/bench.csv)
BENCH_LOG := $(CURDIR)/build/bench.csv
bench: build
	@echo "bench: with $(SIMBODY_SAYS)"
	$(BUILD)/tests/bench_cpg
	$(BUILD)/tests/bench_walk $(BENCH_LOG)
	@if [ -d $(BUILD)/python/cpgwalk ]; then \
	  PYTHONPATH=$(BUILD)/python PYTHONDONTWRITEBYTECODE=1 /usr/bin/python3 tests/bench/bench_python.py; fi
	@if [ "$(SIMBODY)" = package ] && [ -f $(SIMBODY_PREFIX)/FLAGS ]; then \
	  $(MAKE) --no-print-directory bench SIMBODY=release; \
	elif [ "$(SIMBODY)" = package ]; then \
	  echo "bench: the source-built Simbody is not there; \`make simbody-release\` adds its numbers"; \
	fi
	@if [ "$(SIMBODY)" = package ]; then tools/bench-table.sh data/bench.csv $(BENCH_LOG) README.md; \
	  echo "bench: README's speed table from data/bench.csv"; fi

# the last measured time of each long target into data/timings.csv and README
timings:
	@tools/timings.sh data/timings.csv $(TIMINGS) README.md

clean:
	rm -rf $(BUILD)
