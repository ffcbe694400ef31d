# The Yosys area and clock flow (scripts/area, docs/area.md): its estimator
# on hand-counted modules, its gates on a planted partition, and the budget
# and baseline gate on the real RTL. Python 3 with matplotlib is Debian's
# /usr/bin/python3 (the pyenv one on PATH lacks it).
find_program(RBCVR_AREA_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT RBCVR_AREA_PYTHON)
  find_program(RBCVR_AREA_PYTHON NAMES python3)
endif()
find_program(RBCVR_YOSYS NAMES yosys)
if(NOT RBCVR_AREA_PYTHON OR NOT RBCVR_YOSYS)
  message(STATUS "tests/area: python3 or yosys not found, area tests not registered")
  return()
endif()

set(RBCVR_AREA_WORK ${CMAKE_CURRENT_BINARY_DIR}/yosys)

# The CLB estimate, pins and clock of modules counted by hand.
add_test(NAME area_hand_counted
  COMMAND ${RBCVR_AREA_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_hand_counted.py --work ${RBCVR_AREA_WORK})
# The budget and baseline gates fail when they must (planted partition).
add_test(NAME area_checks
  COMMAND ${RBCVR_AREA_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_checks.py --work ${RBCVR_AREA_WORK})
# The two resources besides CLBs (TBUF multiplexers, IOB flip-flops) on
# hand-counted modules, and the TBUF budgets of a part.
add_test(NAME area_models
  COMMAND ${RBCVR_AREA_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_models.py --work ${RBCVR_AREA_WORK})
# The study partition (scripts/area/variants/k1_card.json: the k+1 card of
# the paper's units, reported, not gated): no unit grown > 10 % over
# docs/area_baseline.json, and every unit that exists synthesizes (accept
# growth: scripts/area/area.py --update-baseline). Without the hierarchical
# breakdown and the board, to stay near a minute.
set(RBCVR_AREA_GATE_ARGS --no-breakdown --no-board --quiet --work ${RBCVR_AREA_WORK} --jobs 2)
add_test(NAME area_growth
  COMMAND ${RBCVR_AREA_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/area/area.py --check-growth
          --partition ${PROJECT_SOURCE_DIR}/scripts/area/variants/k1_card.json
          -o ${CMAKE_CURRENT_BINARY_DIR}/k1_card ${RBCVR_AREA_GATE_ARGS})
# The gate: the board (scripts/area/partition.json, docs/board.md), every
# device built, within its part's CLBs, pins, RAM bits and TBUF longlines, at
# most 80 % of its CLBs, within the 30 ns clock, and not grown over the
# baseline.
add_test(NAME area_budget
  COMMAND ${RBCVR_AREA_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/area/area.py --check
          -o ${CMAKE_CURRENT_BINARY_DIR}/board ${RBCVR_AREA_GATE_ARGS})
# The gate fails, naming the path, on a planted timing fault: the 64-bit copy
# of the hand-counted counter, 32.7 ns by hand (tests/area/planted).
add_test(NAME area_planted_timing
  COMMAND sh -c "out=$(\"$0\" \"$1\" --check --partition \"$2\" --baseline \"$3\" --work \"$4\" --no-chart --quiet -o \"$5\" 2>&1); s=$?; echo \"$out\"; echo status $s; test $s -eq 1 && echo \"$out\" | grep -q 'dev_slow (XC4013): the register-to-register path is 32.7 ns, over the 30.0 ns clock: count_o\\[0\\] (FD[A-Z]*) -> ... (66 cells) -> count_o\\[63\\].D'"
          ${RBCVR_AREA_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/area/area.py
          ${CMAKE_CURRENT_SOURCE_DIR}/planted/partition_slow.json ${CMAKE_CURRENT_BINARY_DIR}/no_baseline.json
          ${RBCVR_AREA_WORK} ${CMAKE_CURRENT_BINARY_DIR}/planted_timing/area)
set_tests_properties(area_hand_counted area_checks area_models area_growth area_budget area_planted_timing PROPERTIES
  LABELS area TIMEOUT 900)
# The hand-counted and planted runs share one Yosys cache; do not race on it.
set_tests_properties(area_checks PROPERTIES DEPENDS area_hand_counted)
set_tests_properties(area_budget PROPERTIES DEPENDS area_growth)
set_tests_properties(area_hand_counted area_checks area_models area_growth area_budget area_planted_timing PROPERTIES
  RESOURCE_LOCK rbcvr_area_yosys)

# The 30 ns VU (rtl/vu_fit, scripts/area/variants): within one XC4013 and the
# 30 ns clock, and not grown over its baseline entries (docs/area.md, "Beside
# the paper"). About a minute of Yosys cold, seconds cached.
add_test(NAME area_vu_fit
  COMMAND ${RBCVR_AREA_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_vu_fit.py --work ${RBCVR_AREA_WORK})
set_tests_properties(area_vu_fit PROPERTIES LABELS area TIMEOUT 900 RESOURCE_LOCK rbcvr_area_yosys)

# `rbcvr area` runs the flow and returns its status: 0 within budget, 1 over.
if(TARGET rbcvr)
  set(RBCVR_AREA_CLI_ARGS --work ${RBCVR_AREA_WORK} --no-chart --quiet --check
      --baseline ${CMAKE_CURRENT_BINARY_DIR}/no_baseline.json)
  add_test(NAME area_cli_within_budget
    COMMAND rbcvr area --partition ${CMAKE_CURRENT_SOURCE_DIR}/planted/partition.json
            -o ${CMAKE_CURRENT_BINARY_DIR}/cli/within ${RBCVR_AREA_CLI_ARGS})
  # Exactly status 1 (a gate failed), with the gate's message; sh checks both.
  string(REPLACE ";" " " cli_args "${RBCVR_AREA_CLI_ARGS}")
  add_test(NAME area_cli_over_budget
    COMMAND sh -c "out=$(\"$0\" area --partition ${CMAKE_CURRENT_SOURCE_DIR}/planted/partition_over.json -o ${CMAKE_CURRENT_BINARY_DIR}/cli/over ${cli_args} 2>&1); s=$?; echo \"$out\"; echo status $s; test $s -eq 1 && echo \"$out\" | grep -q '8 CLBs over the budget of 7'"
            $<TARGET_FILE:rbcvr>)
  set_tests_properties(area_cli_within_budget area_cli_over_budget PROPERTIES
    LABELS area TIMEOUT 600 RESOURCE_LOCK rbcvr_area_yosys DEPENDS area_checks)
endif()
