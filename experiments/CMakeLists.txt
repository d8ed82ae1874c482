# every experiment is a small program; each also runs as a short ctest (--quick, temp output)
file(GLOB EXPERIMENT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER EXPERIMENT_SOURCES EXCLUDE REGEX "/harness.cpp$")
add_library(cpgwalk_experiment STATIC harness.cpp)
target_link_libraries(cpgwalk_experiment PUBLIC cpgwalk_core)
foreach(src ${EXPERIMENT_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE cpgwalk_experiment)
  if(NOT name STREQUAL "paper_figures" AND NOT name STREQUAL "claims")
    set(tmp ${CMAKE_BINARY_DIR}/experiment-tests/${name})
    add_test(NAME experiment.${name}
             COMMAND ${name} --quick --data-dir ${tmp}/data --fig-dir ${tmp}/figures)
  endif()
endforeach()

# the paper's figures: a short walk (the fixture), then every figure from it
set(tmp ${CMAKE_BINARY_DIR}/experiment-tests/paper_figures)
add_test(NAME experiment.paper_figures.walk
         COMMAND cpgwalk walk --duration 4 --quiet --out ${tmp}/data/walk.csv
                 --summary ${tmp}/data/walk-summary.json)
set_tests_properties(experiment.paper_figures.walk PROPERTIES FIXTURES_SETUP short_walk)
# the figure ids, read from the registry in paper_figures.cpp (paperFigures): one place
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/paper_figures.cpp PAPER_FIGURE_ENTRIES
     REGEX "^ *{\"[^\"]+\", \"[^\"]+\", (true|false), [A-Za-z]+},$")
set(PAPER_FIGURE_IDS "")
foreach(entry ${PAPER_FIGURE_ENTRIES})
  string(REGEX REPLACE "^ *{\"([^\"]+)\".*" "\\1" id "${entry}")
  list(APPEND PAPER_FIGURE_IDS ${id})
endforeach()
add_test(NAME experiment.paper_figures.registry
         COMMAND paper_figures --check-makefile ${CMAKE_SOURCE_DIR}/Makefile
                 --data-dir ${tmp}/data --fig-dir ${tmp}/figures)
foreach(fig ${PAPER_FIGURE_IDS})
  add_test(NAME experiment.paper_figures.${fig}
           COMMAND paper_figures --quick --figure ${fig} --walk ${tmp}/data/walk.csv
                   --data-dir ${tmp}/data --fig-dir ${tmp}/figures)
  set_tests_properties(experiment.paper_figures.${fig} PROPERTIES FIXTURES_REQUIRED short_walk)
endforeach()

# the claims: their inputs made short (fixtures), then every check must be computable
set(tmp ${CMAKE_BINARY_DIR}/experiment-tests/claims)
add_test(NAME experiment.claims.walk
         COMMAND cpgwalk walk --duration 12 --quiet --out ${tmp}/data/walk.csv
                 --summary ${tmp}/data/walk-summary.json)
add_test(NAME experiment.claims.variants
         COMMAND walk_variants --quick --data-dir ${tmp}/data --fig-dir ${tmp}/figures)
add_test(NAME experiment.claims.cpg
         COMMAND cpg_time_constants --quick --data-dir ${tmp}/data --fig-dir ${tmp}/figures)
set_tests_properties(experiment.claims.walk experiment.claims.variants experiment.claims.cpg
                     PROPERTIES FIXTURES_SETUP claim_inputs)
add_test(NAME experiment.claims
         COMMAND claims --quick --walk ${tmp}/data/walk.csv
                 --walk-summary ${tmp}/data/walk-summary.json
                 --variants ${tmp}/data/walk-variants.json
                 --cpg-summary ${tmp}/data/cpg-time-constants-summary.csv
                 --report-dir ${tmp}/paper --data-dir ${tmp}/data --fig-dir ${tmp}/figures)
set_tests_properties(experiment.claims PROPERTIES FIXTURES_REQUIRED claim_inputs)

# the claims judged (not aborted) on a main walk that falls (the literal output scale) and on one
# that goes backwards (started leaning back): the same variants and CPG inputs
set(claims_fall_sets --set torque.output_scale=1)
set(claims_back_sets --set init.hip_pitch_deg=-10 --set init.ankle_pitch_deg=10)
set(claims_fall_expect "C1: not reproduced[^;]*[(]fell at")
set(claims_back_expect "C1: partly reproduced")
foreach(kind fall back)
  add_test(NAME experiment.claims.${kind}.walk
           COMMAND cpgwalk walk --duration 12 --quiet ${claims_${kind}_sets}
                   --out ${tmp}/data/walk-${kind}.csv
                   --summary ${tmp}/data/walk-${kind}-summary.json)
  set_tests_properties(experiment.claims.${kind}.walk PROPERTIES FIXTURES_SETUP claims_${kind})
  add_test(NAME experiment.claims.${kind}
           COMMAND claims --quick ${claims_${kind}_sets} --walk ${tmp}/data/walk-${kind}.csv
                   --walk-summary ${tmp}/data/walk-${kind}-summary.json
                   --variants ${tmp}/data/walk-variants.json
                   --cpg-summary ${tmp}/data/cpg-time-constants-summary.csv
                   --report-dir ${tmp}/paper-${kind} --data-dir ${tmp}/data-${kind}
                   --fig-dir ${tmp}/figures-${kind})
  set_tests_properties(experiment.claims.${kind} PROPERTIES
                       FIXTURES_REQUIRED "claim_inputs;claims_${kind}"
                       PASS_REGULAR_EXPRESSION "${claims_${kind}_expect}")
endforeach()
