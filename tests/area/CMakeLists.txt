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
# No unit grown > 10 % over docs/area_baseline.json, and every unit that
# exists synthesizes (accept growth: scripts/area/area.py --update-baseline).
# Without the hierarchical breakdown and the board (rbcvr_top is the sum of the
# devices' units, checked there), to stay near a minute.
set(RBCVR_AREA_GATE_ARGS --no-breakdown --no-board --quiet -o ${CMAKE_CURRENT_BINARY_DIR}/area
    --work ${RBCVR_AREA_WORK} --jobs 2)
add_test(NAME area_growth
  COMMAND ${RBCVR_AREA_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/area/area.py --check-growth ${RBCVR_AREA_GATE_ARGS})
# Every device within its budget. Today no device fits (docs/area.md: the VU
# 114 % of an XC4013, the cache 152 %, and no clock within 30 ns; issue 11 is
# open for it), so the budget gate is expected to fail, and this test passes
# only while it fails exactly so: status 1 with a budget message. When the RTL
# fits, this test fails: then make it `area.py --check` plain, and the budget
# gate guards every change. (The growth gate above must pass on its own.)
string(REPLACE ";" " " gate_args "${RBCVR_AREA_GATE_ARGS}")
add_test(NAME area_budget_known_over
  COMMAND sh -c "out=$(\"$0\" \"$1\" --check ${gate_args} 2>&1); s=$?; echo \"$out\"; echo status $s; test $s -eq 1 && echo \"$out\" | grep -q 'over the budget'"
          ${RBCVR_AREA_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/area/area.py)
set_tests_properties(area_budget_known_over PROPERTIES DEPENDS area_growth)
set_tests_properties(area_hand_counted area_checks area_growth area_budget_known_over PROPERTIES LABELS area TIMEOUT 600)
# The hand-counted and planted runs share one Yosys cache; do not race on it.
set_tests_properties(area_checks PROPERTIES DEPENDS area_hand_counted)
set_tests_properties(area_hand_counted area_checks area_growth area_budget_known_over PROPERTIES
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
