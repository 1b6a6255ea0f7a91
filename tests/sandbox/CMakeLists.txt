# Sandbox tests: scenario files, the CLI contract, the loop, whole-scenario outcomes.
include(${CMAKE_CURRENT_SOURCE_DIR}/scenario_file.cmake)

find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(CHECK_RUN ${PROJECT_SOURCE_DIR}/tools/check_run.py)
set(SCENARIOS ${PROJECT_SOURCE_DIR}/assets/scenarios)
set(RUNS ${PROJECT_BINARY_DIR}/test-runs)

stringnet_add_test(test_sandbox
  SOURCES test_cli.cpp test_cli_tools.cpp test_simulation.cpp test_min_time_box2d.cpp
          test_faults.cpp test_capture.cpp test_barrier_loop.cpp test_outputs.cpp
          test_crossing_reach.cpp test_sinks.cpp test_closest_pairs.cpp
  LIBS stringnet::sandbox
  LABELS sandbox)
target_compile_definitions(test_sandbox PRIVATE STRINGNET_EXE="$<TARGET_FILE:stringnet>"
                           STRINGNET_TEST_RUNS="${RUNS}")
# The internal header it tests (crossing_reach.hpp) is in sandbox/src/.
target_include_directories(test_sandbox PRIVATE ${PROJECT_SOURCE_DIR}/sandbox/src)
add_dependencies(test_sandbox stringnet)
include(${CMAKE_CURRENT_SOURCE_DIR}/sweep.cmake)

# Faults from outside a running `stringnet run`: signals, kill -9 (with its ffmpeg), a full disk
# (a 64 KiB tmpfs: skipped, exit 77, where the test cannot mount one).
foreach(case signals kill9 tmpfs)
  add_test(NAME faults.${case}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_faults_test.py
            --stringnet $<TARGET_FILE:stringnet>
            --scenario ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/minimal.json
            --out ${RUNS}/faults_${case} ${case})
  set_tests_properties(faults.${case} PROPERTIES LABELS "sandbox;faults" TIMEOUT 300
                       SKIP_RETURN_CODE ${STRINGNET_SKIP_RETURN_CODE} RESOURCE_LOCK faults_${case})
endforeach()

# Whole scenarios (scenario_test.py): run, then the independent check of the logs
# (tools/check_run.py), then the scenario's own expectations.
function(stringnet_scenario_test name scenario)
  cmake_parse_arguments(S "" "TIMEOUT" "RUN_ARGS;CHECK_ARGS;EXPECT_ARGS;LABELS" ${ARGN})
  add_test(NAME scenario.${name}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/scenario_test.py
            --stringnet $<TARGET_FILE:stringnet> --check-run ${CHECK_RUN}
            --scenario ${scenario} --out ${RUNS}/${name}
            "--run-args=${S_RUN_ARGS}" "--check-args=${S_CHECK_ARGS}" ${S_EXPECT_ARGS})
  if(NOT S_TIMEOUT)
    set(S_TIMEOUT 900)
  endif()
  # LABELS: more labels; `large` (minutes of a run even in Release) keeps a test out of the
  # sanitizer run (.ci/run).
  set(labels scenario slow ${S_LABELS})
  set_tests_properties(scenario.${name} PROPERTIES LABELS "${labels}" TIMEOUT ${S_TIMEOUT})
endfunction()

stringnet_scenario_test(plain_minimal ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/minimal.json
  RUN_ARGS "--controllers plain --t-max 20"
  EXPECT_ARGS --outcome timeout)

# The authors' code configuration (8 attackers, 6 defenders): herded, every invariant kept.
stringnet_scenario_test(reference_8v6 ${SCENARIOS}/reference_8v6.json
  CHECK_ARGS "--require-herded"
  EXPECT_ARGS --outcome herded --ratios-below-one --nets 6)
# ... and with 20 random jitters of the initial positions (20 m, both teams).
stringnet_scenario_test(reference_8v6_jitter ${SCENARIOS}/reference_8v6.json
  CHECK_ARGS "--require-herded"
  EXPECT_ARGS --outcome herded --ratios-below-one --seeds 1..20 --jitter 20
  TIMEOUT 1800)
# The seed paper's run (CDC 2020 §V): two identified splits (5 + 13, then 6 + 7), three closed
# nets of 5, 6 and 7 defenders, each herded to its closest safe area (the 5 to S2, the 6 and the
# 7 to S1, as in the paper's Fig. 3), nobody in P, no crossing.
stringnet_scenario_test(paper_18v18 ${SCENARIOS}/paper_18v18.json
  CHECK_ARGS "--require-herded"
  EXPECT_ARGS --outcome herded --ratios-below-one --splits 5+13,6+7 --nets 5,6,7 --closest-safe
              --safe-by-size 5:2,6:1,7:1)
# Enclosure re-plan (docs/method.md, Enclosing): attackers slip round the semicircle's ends and
# the swarm's radius outgrows the planned net; the net is re-planned and closes.
stringnet_scenario_test(enclose_recover_24v24 ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/enclose_recover_24v24.json
  CHECK_ARGS "--require-herded"
  EXPECT_ARGS --outcome herded --ratios-below-one --nets 24)
# Splits at any time (docs/method.md, Assignment and group splitting): the swarm splits while the
# defenders gather; each part gets its own re-planned gathering line at once.
stringnet_scenario_test(split_gathering_12v12 ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/split_gathering_12v12.json
  CHECK_ARGS "--require-herded"
  EXPECT_ARGS --outcome herded --ratios-below-one --splits 4+8 --events gathering_replanned=split)
# Stall rule (docs/method.md): diverging parts; a group that does not gain on its part stalls and,
# its new line too late to be formed (docs/method.md "Merged swarms near P"), encloses it in place.
stringnet_scenario_test(stall_23v23 ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/stall_23v23.json
  CHECK_ARGS "--require-herded"
  EXPECT_ARGS --outcome herded --ratios-below-one --splits 4+7+12,5+7
              --events gathering_replanned=split,stall,enclose_in_place=stall)
# Strays (docs/method.md, Interception): one attacker and a pair break away from the paper's
# swarm while the defenders gather; three defenders leave the line's ends and capture them, the
# other 15 attackers are herded by the net of the remaining 15 defenders.
stringnet_scenario_test(strays_18v18 ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/strays_18v18.json
  CHECK_ARGS "--require-herded"
  EXPECT_ARGS --outcome herded --ratios-below-one --captured 3 --nets 15)
# A swarm that dissolves (docs/method.md "Runs that are not herded"): a part of 4 is identified
# and given a group of 4, then falls apart into 1 + 2 + 1 heading different ways. With no cluster
# of m_pts left and wider than its radius bound, all four are strays: captured (at main the group
# chased them with a net that never closed and attacker 13 reached P at 270 s).
stringnet_scenario_test(dissolve_18v18 ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/dissolve_18v18.json
  CHECK_ARGS "--require-herded"
  EXPECT_ARGS --outcome herded --ratios-below-one --captured 4 --nets 14)
# The adaptive attackers (docs/method.md "Adaptive attackers") against the StringNet defenders on
# the authors' configuration: they split by themselves (4 + 4 at 69 s); every invariant of
# check_run holds (no crossing, speeds within 1.02 v̄), whatever the outcome. (Before the contact
# speed rule the defenders' group 1 dragged its strings into attackers 2 and 5 at up to 10.5 m/s
# and pushed them to 1.41 v̄_a.)
stringnet_scenario_test(reference_8v6_adaptive ${SCENARIOS}/reference_8v6.json
  RUN_ARGS "--attackers adaptive"
  EXPECT_ARGS --attacker-splits 4+4)
# The attach rule's contact part (docs/method.md "Speed bounds in contact"): the adaptive attackers
# split by themselves. Before "Merged swarms near P" (10 + 10, then 5 + 5 twice) a herding net
# re-attached a string, only where the contact speed rule already held for it (without the rule
# that string attached next to an attacker and pushed it to 1.22 v̄_a). Since then the parts
# (10 + 10) merge near P and the joined group encloses them in place: no re-attach while herding
# (the attach rule's own test is in tests/controllers/test_contact_speed.cpp). Herded with every
# invariant.
stringnet_scenario_test(adaptive_attach_20v20 ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/adaptive_attach_20v20.json
  CHECK_ARGS "--require-herded"
  EXPECT_ARGS --outcome herded --ratios-below-one --attacker-splits 10+10
              --events enclose_in_place=merge)
# Pair braking (docs/method.md "Pair braking"): the adaptive attackers split 9 + 9, the parts meet
# head-on in front of P and fly through each other; before the rule attackers of the two parts
# touched (Δ_a^a 1.06). Herded with every invariant.
stringnet_scenario_test(parts_meet_18v18 ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/parts_meet_18v18.json
  CHECK_ARGS "--require-herded"
  EXPECT_ARGS --outcome herded --ratios-below-one --attacker-splits 9+9)
# Merged swarms near P (docs/method.md "Merged swarms near P"): the adaptive attackers split 8 + 8,
# the parts converge in front of P and the two groups merge when the merged swarm's gathering line
# cannot be formed in time; the joined group encloses it where it is (before the rule it
# re-gathered that line and was breached while seeking). Herded with every invariant.
stringnet_scenario_test(merge_near_p_16v16 ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/merge_near_p_16v16.json
  CHECK_ARGS "--require-herded"
  EXPECT_ARGS --outcome herded --ratios-below-one --attacker-splits 8+8
              --events group_merge,enclose_in_place=merge)
# A swarm held in another group's net (docs/method.md "A swarm held in another group's net"):
# paper_like seed 158, group 0's net closes round swarm 1 too at 144.7 s; swarm 1 joins group 0's
# swarm and group 1 is dissolved (before the rule group 1 went on enclosing swarm 1 inside that
# net: a timeout). Herded with every invariant. (The fixture of the rule's first test, adaptive
# seed 101, is since "Overlapping nets" a case of that rule, which acts first.)
stringnet_scenario_test(held_swarm_19v19 ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/held_swarm_19v19.json
  CHECK_ARGS "--require-herded"
  EXPECT_ARGS --outcome herded --ratios-below-one --events swarm_held)
# Overlapping nets (docs/method.md "Overlapping nets"): paper_like seed 36, the 12 split into three
# parts of 4; groups 2 and 3 enclose two of them side by side on circles that overlap. Before the
# rule group 2 stalled, group 3's net trapped three of its defenders and swarm 2 reached P at
# 365.9 s; with it the two groups join at 117.5 s and enclose both parts as one swarm. Herded with
# every invariant.
stringnet_scenario_test(overlap_nets_16v16 ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/overlap_nets_16v16.json
  CHECK_ARGS "--require-herded"
  EXPECT_ARGS --outcome herded --ratios-below-one --events group_merge,enclose_in_place=nets_overlap)
# The contact speed rule (docs/method.md "Speed bounds in contact"): paper_like seed 38, strings
# sweep into attackers in 334 ticks while the nets seek and enclose; every speed stays within
# 1.02 v̄, no crossing, herded with every invariant. (The first fixture, seed 2, swept in about 900
# ticks, 1.37 v̄_a without the rule; since "Overlapping nets" its groups join before their strings
# sweep.)
stringnet_scenario_test(contact_sweep_19v19 ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/contact_sweep_19v19.json
  CHECK_ARGS "--require-herded"
  EXPECT_ARGS --outcome herded --ratios-below-one --min-string-contacts 200)
# Defenders of different groups (docs/method.md "Defenders of different groups"): two groups'
# lines seek through each other; the pair part of the contact speed rule keeps their discs apart
# (0.90 m, Δ_d^d = 1.11 without it); herded with every invariant, the two strays captured.
stringnet_scenario_test(groups_pass_20v20 ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/groups_pass_20v20.json
  CHECK_ARGS "--require-herded"
  EXPECT_ARGS --outcome herded --ratios-below-one --captured 2)
# Taut strings do not tow (docs/method.md "Taut strings do not tow"): paper_like seed 118, two
# seeking defenders of groups 0 and 1, each towed by its taut string into the other (41.9 N and
# 20 N); the pair part of the contact speed rule brakes both, but their taut neighbours kept
# following them and pulled on, and their discs overlapped (Δ_d^d = 1.026). Herded with every
# invariant.
stringnet_scenario_test(tow_pass_17v17 ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/tow_pass_17v17.json
  CHECK_ARGS "--require-herded"
  EXPECT_ARGS --outcome herded --ratios-below-one)
# The same rule on a defender's speed: many_swarms seed 79, a gathering defender at full thrust
# towed on by its taut string reached 1.027 v̄_d. Herded with every speed within 1.02 v̄.
stringnet_scenario_test(tow_speed_22v22 ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/tow_speed_22v22.json
  CHECK_ARGS "--require-herded"
  EXPECT_ARGS --outcome herded --ratios-below-one)
# Large teams (docs/method.md "Large teams"): five swarms of 60 against 300 defenders. The
# re-planned lines of the split at 0.02 s hold 21 each (3 nets' worth, the rest in reserve; at
# main the lines of 50 never closed) and defenders trapped in another group's closed net ride
# with it (at the first rule alone group 0's defender 79 was held in group 4's net and swarm 0
# reached P), and groups 0 and 4, whose swarms 0 and 3 fly side by side, join when their
# formation circles overlap (docs/method.md "Overlapping nets"; before that rule herded at
# 996.0 s; since "Taut strings do not tow" at 906.9 s): herded with every invariant. About 1.5
# minutes of wall here, label `large`.
stringnet_scenario_test(large_300v300 ${SCENARIOS}/large_300v300.json
  RUN_ARGS "--no-render"
  CHECK_ARGS "--require-herded"
  EXPECT_ARGS --outcome herded --events trapped,reserve,enclose_in_place=nets_overlap
  LABELS large
  TIMEOUT 1800)
# Crowded first lines (docs/method.md "Large teams"): large dev seed 99, 100 a side, the line of
# all in time. Before the rule the net of 100 round a swarm of radius 45 m (slots 3.4 m apart,
# inside the 6 m avoidance band) never closed and an attacker reached P at 531 s; with it 27
# gather (the rest are the reserve) and the swarm is herded with every invariant. About 40 s of
# wall here, label `large`.
stringnet_scenario_test(crowded_100v100 ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/crowded_100v100.json
  RUN_ARGS "--no-render"
  CHECK_ARGS "--require-herded"
  EXPECT_ARGS --outcome herded --ratios-below-one --events reserve
  LABELS large
  TIMEOUT 1200)
# The paper run with the rope barrier model (chains of links, 4 substeps, the default link
# damping): herded, speeds within v̄, nobody in P (a rope bends, so check_run judges crossings of
# rope runs by breaches).
stringnet_scenario_test(paper_18v18_rope ${SCENARIOS}/paper_18v18.json
  RUN_ARGS "--set strings.model=rope --set world.substeps=4"
  CHECK_ARGS "--require-herded"
  EXPECT_ARGS --outcome herded --nets 5,6,7)
# Ropes in the contact speed rule (docs/method.md "Speed bounds in contact", "Ropes"): a rope
# sagging 13 m off its chord drags an attacker at 1.098 v̄_a when the rule sees only the chord;
# with the rope's path sensed, herded with every speed within 1.02 v̄.
stringnet_scenario_test(rope_sag_16v16 ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/rope_sag_16v16.json
  CHECK_ARGS "--require-herded"
  EXPECT_ARGS --outcome herded --min-string-contacts 200)
# The whip (docs/method.md "Speed bounds in contact", "The whip"; rope dev seed 60): a hairpin
# rope swinging round its ends drove the attacker between its legs at 1.183 v̄_a when its points
# were taken to move at its ends' velocity; with its links' velocities sensed (and a contact at
# each of its nearest points) 1.022 v̄_a, the links' own momentum while the ends are held at their
# bound, hence the bound of 1.03 here (not the 1.02 of the other tests). Herded, no crossing.
stringnet_scenario_test(rope_whip_16v16 ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/rope_whip_16v16.json
  CHECK_ARGS "--require-herded --speed-bound 1.03"
  EXPECT_ARGS --outcome herded --min-string-contacts 200 --speed-bound 1.03)

# The rod's solver lead (docs/method.md "Speed bounds in contact", "The solver's lead"; singles
# dev seed 189): strings meeting and pushing attackers; with the push bound alone Box2D's lagging
# solve of the collision rod carried an attacker to 1.028 v̄_a; with the impact bound and the lead,
# herded with every invariant (every speed within 1.02 v̄). (The first fixture, adaptive dev seed
# 192, no longer has a string contact since "A swarm held in another group's net".)
stringnet_scenario_test(impact_push_18v18 ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/impact_push_18v18.json
  CHECK_ARGS "--require-herded"
  EXPECT_ARGS --outcome herded --min-string-contacts 200)

# Mutation test (tests/sandbox/mutation_test.py): 1000 mutated copies of the shipped scenarios
# and the fixture through `validate` and a 2-second `run`; each exits 0 or 2 within 10 s.
add_test(NAME mutation.scenarios
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/mutation_test.py
          --stringnet $<TARGET_FILE:stringnet> --out ${RUNS}/mutation --cases 1000 --seed 1
          --jobs 2 ${SCENARIOS}/paper_18v18.json ${SCENARIOS}/reference_8v6.json
          ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/minimal.json)
set_tests_properties(mutation.scenarios PROPERTIES LABELS "mutation;slow" TIMEOUT 1800)
