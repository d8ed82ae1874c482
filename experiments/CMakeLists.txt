# every experiment is a small program; each also runs as a short ctest (--quick, temp output)
file(GLOB EXPERIMENT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER EXPERIMENT_SOURCES EXCLUDE REGEX "/harness.cpp$")
add_library(cpgwalk_experiment STATIC harness.cpp)
target_link_libraries(cpgwalk_experiment PUBLIC cpgwalk_core)
# each short run checked by experiments/expect-outputs.sh: exit 0, every CSV it says it wrote
# holds the rows it says, every figure is an image, and a line with its result's numbers
set(expect ${CMAKE_CURRENT_SOURCE_DIR}/expect-outputs.sh)
set(expect_cpg_oscillation_region --expect "agree at [0-9]+ of [0-9]+ grid points")
set(expect_cpg_period_amplitude --expect "within [0-9.]+ % of the simulated period")
set(expect_cpg_time_constants --expect "period [0-9.]+ s, amplitude [0-9.]+")
set(expect_ladder --expect "ladder: [0-9]+ rungs, [1-9][0-9]* walks")
set(expect_limit_sweep --expect "the limits engage in [0-9]+ of [0-9]+ cells")
set(expect_search_walk --expect "candidate [0-9]+ [(]score [0-9.]+")
set(expect_stability --expect "largest [|]multiplier[|] [0-9.]+")
set(expect_walk_variants --expect "no-feedback: (completed|fell) .* m/s")
foreach(src ${EXPERIMENT_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE cpgwalk_experiment)
  if(NOT name STREQUAL "paper_figures" AND NOT name STREQUAL "claims"
     AND NOT name STREQUAL "analysis_maps" AND NOT name STREQUAL "ladder_claims")
    set(tmp ${CMAKE_BINARY_DIR}/experiment-tests/${name})
    add_test(NAME experiment.${name}
             COMMAND ${expect} ${expect_${name}} -- $<TARGET_FILE:${name}> --quick
                     --data-dir ${tmp}/data --fig-dir ${tmp}/figures)
  endif()
endforeach()

# the ladder's judgement reads what the ladder's search wrote (its short run is the fixture)
set_tests_properties(experiment.ladder PROPERTIES FIXTURES_SETUP ladder_search)
set(tmp ${CMAKE_BINARY_DIR}/experiment-tests/ladder)
# the search split over shards rung by rung (with two starts per try, so that every rung has
# units to split) gives the same data bytes as one run
set(shtmp ${CMAKE_BINARY_DIR}/experiment-tests/ladder-shards)
add_test(NAME experiment.ladder.single_starts
         COMMAND ladder --quick --starts 2 --data-dir ${shtmp}/single --fig-dir ${shtmp}/figures)
set_tests_properties(experiment.ladder.single_starts PROPERTIES FIXTURES_SETUP ladder_starts)
add_test(NAME experiment.ladder.shards
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ladder-shards.sh $<TARGET_FILE:ladder> 3
                 ${shtmp}/sharded ${shtmp}/figures --quick --starts 2)
set_tests_properties(experiment.ladder.shards PROPERTIES FIXTURES_SETUP ladder_sharded)
foreach(f ladder/ladder-search.csv ladder/ladder-rungs.csv ladder/ladder-population.csv)
  add_test(NAME experiment.ladder.shards_equal_single.${f}
           COMMAND ${CMAKE_COMMAND} -E compare_files ${shtmp}/sharded/${f} ${shtmp}/single/${f})
  set_tests_properties(experiment.ladder.shards_equal_single.${f} PROPERTIES
                       FIXTURES_REQUIRED "ladder_starts;ladder_sharded")
endforeach()
# a search stopped after rung 1 and resumed (its record taken as the journal) gives one run's bytes
add_test(NAME experiment.ladder.partial
         COMMAND ladder --quick --max-rungs 2 --data-dir ${shtmp}/resumed --fig-dir ${shtmp}/figures)
set_tests_properties(experiment.ladder.partial PROPERTIES FIXTURES_SETUP ladder_partial)
add_test(NAME experiment.ladder.resume
         COMMAND ladder --quick --resume --data-dir ${shtmp}/resumed --fig-dir ${shtmp}/figures)
set_tests_properties(experiment.ladder.resume PROPERTIES FIXTURES_REQUIRED ladder_partial
                     FIXTURES_SETUP ladder_resumed)
foreach(f ladder/ladder-search.csv ladder/ladder-rungs.csv ladder/ladder-population.csv)
  add_test(NAME experiment.ladder.resume_equals_single.${f}
           COMMAND ${CMAKE_COMMAND} -E compare_files ${shtmp}/resumed/${f} ${shtmp}/single/${f})
  set_tests_properties(experiment.ladder.resume_equals_single.${f} PROPERTIES
                       FIXTURES_REQUIRED "ladder_starts;ladder_resumed")
endforeach()
# the leave-one-out searches, and their table again from their record alone (the best walks
# walked again): the same bytes
set(lootmp ${CMAKE_BINARY_DIR}/experiment-tests/ladder-loo)
add_test(NAME experiment.ladder.leave_one_out
         COMMAND ladder --quick --leave-one-out --data-dir ${lootmp}/run --fig-dir ${lootmp}/figures)
set_tests_properties(experiment.ladder.leave_one_out PROPERTIES FIXTURES_SETUP ladder_loo)
add_test(NAME experiment.ladder.leave_one_out_replay
         COMMAND ladder --quick --leave-one-out --replay
                 --record ${lootmp}/run/ladder/leave-one-out-search.csv
                 --data-dir ${lootmp}/replay --fig-dir ${lootmp}/figures)
set_tests_properties(experiment.ladder.leave_one_out_replay PROPERTIES FIXTURES_REQUIRED ladder_loo
                     FIXTURES_SETUP ladder_loo_replay)
add_test(NAME experiment.ladder.leave_one_out_replay_equals_run
         COMMAND ${CMAKE_COMMAND} -E compare_files ${lootmp}/replay/ladder/leave-one-out.csv
                 ${lootmp}/run/ladder/leave-one-out.csv)
set_tests_properties(experiment.ladder.leave_one_out_replay_equals_run PROPERTIES
                     FIXTURES_REQUIRED ladder_loo_replay)
add_test(NAME experiment.ladder_claims
         COMMAND ladder_claims --quick --data-dir ${tmp}/data --fig-dir ${tmp}/figures)
set_tests_properties(experiment.ladder_claims PROPERTIES FIXTURES_REQUIRED ladder_search
                     FIXTURES_SETUP ladder_single)
# a population file that is also the run's output is refused (exit 2) and left intact
add_test(NAME experiment.ladder_claims.input_is_output
         COMMAND sh -c "rm -rf \"$1\" && mkdir -p \"$1\" && cp \"$2\" \"$1/claims-population.csv\" && \
                        cp \"$1/claims-population.csv\" \"$1/before.csv\" && \
                        { \"$3\" --quick --rung-dir \"$4\" --population \"$1/claims-population.csv\" \
                          --data-dir \"$1\" --fig-dir \"$1\" >/dev/null 2>&1; [ $? -eq 2 ]; } && \
                        cmp \"$1/claims-population.csv\" \"$1/before.csv\""
                 sh ${tmp}/input-is-output ${tmp}/data/ladder/ladder-population.csv
                 $<TARGET_FILE:ladder_claims> ${tmp}/data/params/ladder)
set_tests_properties(experiment.ladder_claims.input_is_output PROPERTIES
                     FIXTURES_REQUIRED ladder_search)
# ... in two shards merged: the single run's bytes
foreach(i 0 1)
  add_test(NAME experiment.ladder_claims.shard.${i}
           COMMAND ladder_claims --quick --shard ${i}/2 --jobs 1 --rung-dir ${tmp}/data/params/ladder
                   --population ${tmp}/data/ladder/ladder-population.csv
                   --data-dir ${tmp}/shards --fig-dir ${tmp}/shards)
  set_tests_properties(experiment.ladder_claims.shard.${i} PROPERTIES
                       FIXTURES_REQUIRED ladder_search FIXTURES_SETUP ladder_shards)
  list(APPEND ladder_parts ${tmp}/shards/claims-ladder.part-${i}-of-2.csv)
endforeach()
add_test(NAME experiment.ladder_claims.merge
         COMMAND ladder_claims --quick --merge ${ladder_parts} --rung-dir ${tmp}/data/params/ladder
                 --population ${tmp}/data/ladder/ladder-population.csv
                 --data-dir ${tmp}/merged --fig-dir ${tmp}/merged)
set_tests_properties(experiment.ladder_claims.merge PROPERTIES FIXTURES_REQUIRED ladder_shards
                     FIXTURES_SETUP ladder_merged)
add_test(NAME experiment.ladder_claims.merge_equals_single
         COMMAND ${CMAKE_COMMAND} -E compare_files ${tmp}/merged/claims-ladder.csv
                 ${tmp}/data/claims-ladder.csv)
set_tests_properties(experiment.ladder_claims.merge_equals_single PROPERTIES
                     FIXTURES_REQUIRED "ladder_single;ladder_merged")
# the label "slow" (left out by `make test-sanitize`): the judgement's walks, here and in its
# fixtures (a test's fixtures would run for it), and the stability analysis
set_tests_properties(experiment.ladder_claims experiment.ladder_claims.shard.0
                     experiment.ladder_claims.shard.1 experiment.ladder_claims.merge
                     experiment.ladder_claims.merge_equals_single experiment.stability
                     PROPERTIES LABELS slow)

# the paper's figures: a short walk (the fixture), then every figure from it
set(tmp ${CMAKE_BINARY_DIR}/experiment-tests/paper_figures)
add_test(NAME experiment.paper_figures.walk
         COMMAND cpgwalk walk --duration 4 --quiet --out ${tmp}/data/walk.csv
                 --summary ${tmp}/data/walk-summary.json)
set_tests_properties(experiment.paper_figures.walk PROPERTIES FIXTURES_SETUP short_walk)
# the Makefile's dry run makes every figure of `paper_figures --list` once, with its id and
# from the main walk when the list says so, and runs every map of `analysis_maps --list`
add_test(NAME experiment.paper_figures.registry
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/makefile-check.sh ${CMAKE_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR})

# the claims: their inputs made short (fixtures), then every check must be computable
set(tmp ${CMAKE_BINARY_DIR}/experiment-tests/claims)
add_test(NAME experiment.claims.walk
         COMMAND cpgwalk walk --duration 12 --quiet --out ${tmp}/data/walk.csv
                 --summary ${tmp}/data/walk-summary.json --samples ${tmp}/data/walk-samples.csv)
add_test(NAME experiment.claims.variants
         COMMAND walk_variants --quick --data-dir ${tmp}/data --fig-dir ${tmp}/figures)
add_test(NAME experiment.claims.cpg
         COMMAND cpg_time_constants --quick --data-dir ${tmp}/data --fig-dir ${tmp}/figures)
set_tests_properties(experiment.claims.walk experiment.claims.variants experiment.claims.cpg
                     PROPERTIES FIXTURES_SETUP claim_inputs)
add_test(NAME experiment.claims
         COMMAND claims --quick --walk ${tmp}/data/walk.csv
                 --walk-summary ${tmp}/data/walk-summary.json
                 --walk-samples ${tmp}/data/walk-samples.csv
                 --variants ${tmp}/data/walk-variants.json
                 --cpg-summary ${tmp}/data/cpg-time-constants-summary.csv
                 --report-dir ${tmp}/paper --data-dir ${tmp}/data --fig-dir ${tmp}/figures)
set_tests_properties(experiment.claims PROPERTIES FIXTURES_REQUIRED claim_inputs)

# the claims judged (not aborted) on a main walk that falls (the literal output scale) and on one
# that goes backwards (started leaning back): the same variants and CPG inputs
set(claims_fall_sets --set torque.output_scale=1)
set(claims_back_sets --set init.hip_pitch_deg=-9.5 --set init.ankle_pitch_deg=9.5)
set(claims_fall_expect "C1: not reproduced.*[(]the main walk fell at")
# it completes with both feet stepping but goes backwards: stepping in place is no walk
set(claims_back_expect "C1: not reproduced.*completed 12.0 s[;] speed -0")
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

# the analysis maps: each map short (list_tests.cmake, below); kh-kk in 3 shards merged gives
# the single run's bytes
set(tmp ${CMAKE_BINARY_DIR}/experiment-tests/analysis_maps)
foreach(i 0 1 2)
  add_test(NAME experiment.analysis_maps.shard.${i}
           COMMAND analysis_maps --quick --map kh-kk --shard ${i}/3 --jobs 1
                   --data-dir ${tmp}/shards --fig-dir ${tmp}/shards)
  set_tests_properties(experiment.analysis_maps.shard.${i} PROPERTIES FIXTURES_SETUP map_shards)
  list(APPEND map_parts ${tmp}/shards/kh-kk.part-${i}-of-3.csv)
endforeach()
add_test(NAME experiment.analysis_maps.merge
         COMMAND analysis_maps --quick --map kh-kk --merge ${map_parts}
                 --data-dir ${tmp}/merged --fig-dir ${tmp}/merged)
set_tests_properties(experiment.analysis_maps.merge PROPERTIES FIXTURES_REQUIRED map_shards
                     FIXTURES_SETUP map_merged)
add_test(NAME experiment.analysis_maps.merge_equals_single
         COMMAND ${CMAKE_COMMAND} -E compare_files ${tmp}/merged/kh-kk.csv ${tmp}/data/kh-kk.csv)
set_tests_properties(experiment.analysis_maps.merge_equals_single PROPERTIES
                     FIXTURES_REQUIRED "map_single;map_merged")
add_test(NAME experiment.analysis_maps.report
         COMMAND analysis_maps --quick --report ${tmp}/report.md --data-dir ${tmp}/data
                 --fig-dir ${tmp}/figures)
set_tests_properties(experiment.analysis_maps.report PROPERTIES FIXTURES_REQUIRED map_single
                     PASS_REGULAR_EXPRESSION "from [1-9][0-9]* fragments")

# The lists the build takes from the programs' --list (lists.cmake): generated/lists.mk for the
# Makefile (the figure rules, `make analysis`'s maps) and generated/lists.cmake for ctest, which
# adds a test per figure and per map from it (list_tests.cmake, a TEST_INCLUDE_FILES file).
set(CPGWALK_LISTS_MK ${CMAKE_BINARY_DIR}/generated/lists.mk)
set(CPGWALK_LISTS_CTEST ${CMAKE_BINARY_DIR}/generated/lists.cmake)
add_custom_command(OUTPUT ${CPGWALK_LISTS_MK} ${CPGWALK_LISTS_CTEST}
  COMMAND ${CMAKE_COMMAND} -DPAPER_FIGURES=$<TARGET_FILE:paper_figures>
          -DANALYSIS_MAPS=$<TARGET_FILE:analysis_maps> -DMAKE_OUT=${CPGWALK_LISTS_MK}
          -DCTEST_OUT=${CPGWALK_LISTS_CTEST} -P ${CMAKE_CURRENT_SOURCE_DIR}/lists.cmake
  DEPENDS paper_figures analysis_maps ${CMAKE_CURRENT_SOURCE_DIR}/lists.cmake
  COMMENT "Writing the lists of paper_figures --list and analysis_maps --list")
add_custom_target(experiment_lists ALL DEPENDS ${CPGWALK_LISTS_MK} ${CPGWALK_LISTS_CTEST})
set(figures_tmp ${CMAKE_BINARY_DIR}/experiment-tests/paper_figures)
set(maps_tmp ${CMAKE_BINARY_DIR}/experiment-tests/analysis_maps)
set(slow_maps push)  # the maps whose short run gets the label "slow"
string(CONFIGURE [=[
# the per-figure and per-map ctests (made by experiments/CMakeLists.txt): every figure drawn
# from the short walk, every map short
if(NOT EXISTS "@CPGWALK_LISTS_CTEST@")
  add_test(experiment.lists_NOT_BUILT "@CMAKE_COMMAND@" -E cat "@CPGWALK_LISTS_CTEST@")
  return()
endif()
include("@CPGWALK_LISTS_CTEST@")
set(slow_maps @slow_maps@)
foreach(fig IN LISTS CPGWALK_PAPER_FIGURE_IDS)
  add_test(experiment.paper_figures.${fig} "@expect@" -- "$<TARGET_FILE:paper_figures>" --quick --figure ${fig}
           --walk "@figures_tmp@/data/walk.csv" --data-dir "@figures_tmp@/data"
           --fig-dir "@figures_tmp@/figures")
  set_tests_properties(experiment.paper_figures.${fig} PROPERTIES FIXTURES_REQUIRED short_walk)
endforeach()
foreach(map IN LISTS CPGWALK_ANALYSIS_MAPS)
  add_test(experiment.analysis_maps.${map} "@expect@" -- "$<TARGET_FILE:analysis_maps>" --quick --map ${map}
           --data-dir "@maps_tmp@/data" --fig-dir "@maps_tmp@/figures")
  if(map STREQUAL "kh-kk")
    set_tests_properties(experiment.analysis_maps.kh-kk PROPERTIES FIXTURES_SETUP map_single)
  endif()
  list(FIND slow_maps ${map} slow)
  if(NOT slow EQUAL -1)
    set_tests_properties(experiment.analysis_maps.${map} PROPERTIES LABELS slow)
  endif()
endforeach()
]=] list_tests @ONLY)
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/list_tests.cmake CONTENT "${list_tests}")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES
             ${CMAKE_CURRENT_BINARY_DIR}/list_tests.cmake)
