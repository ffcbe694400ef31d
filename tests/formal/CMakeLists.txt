# Formal proofs (scripts/formal.sh, docs/formal.md): the PCI master's protocol
# rules and the element arbiter, with Yosys, ABC and yosys-smtbmc + z3.  The
# script exits 77 when a tool is missing, which ctest reports as skipped.
find_program(RBCVR_FORMAL_BASH NAMES bash)
if(NOT RBCVR_FORMAL_BASH)
  message(STATUS "tests/formal: bash not found, formal tests not registered")
  return()
endif()
set(RBCVR_FORMAL_SCRIPT ${PROJECT_SOURCE_DIR}/scripts/formal.sh)

# Every proof and cover of the quick set (the CI budget: about 3 minutes of CPU;
# the timeout leaves room for a machine shared with other builds).
add_test(NAME formal_quick
  COMMAND ${CMAKE_COMMAND} -E env RBCVR_FORMAL_OUT=${CMAKE_CURRENT_BINARY_DIR}/out
          ${RBCVR_FORMAL_BASH} ${RBCVR_FORMAL_SCRIPT} --quick)
set_tests_properties(formal_quick PROPERTIES LABELS formal TIMEOUT 1500 SKIP_RETURN_CODE 77)

# Planted bugs: copies of the master, the target and the cache controller with
# one line changed must fail their proof (the script checks the traces too).
add_test(NAME formal_planted
  COMMAND ${CMAKE_COMMAND} -E env RBCVR_FORMAL_OUT=${CMAKE_CURRENT_BINARY_DIR}/out
          ${RBCVR_FORMAL_BASH} ${RBCVR_FORMAL_SCRIPT} --planted)
set_tests_properties(formal_planted PROPERTIES LABELS formal TIMEOUT 600 SKIP_RETURN_CODE 77)

# RTL coverage (scripts/coverage.sh --quick, docs/formal.md "Coverage"): only
# in the coverage build (-DRBCVR_COVERAGE=ON, which scripts/coverage.sh
# configures as build-cov), where the RTL suites are verilated with coverage;
# it fails if a functional cover point of rtl/formal/*_cover.v has no hit.
# ctest --test-dir build-cov -L coverage (about a minute once built).
if(RBCVR_COVERAGE)
  add_test(NAME coverage_quick
    COMMAND ${CMAKE_COMMAND} -E env RBCVR_COVERAGE_BUILD=${CMAKE_BINARY_DIR}
            RBCVR_COVERAGE_OUT=${CMAKE_CURRENT_BINARY_DIR}/coverage
            ${RBCVR_FORMAL_BASH} ${PROJECT_SOURCE_DIR}/scripts/coverage.sh --quick --no-build)
  set_tests_properties(coverage_quick PROPERTIES LABELS coverage TIMEOUT 900 SKIP_RETURN_CODE 77)
endif()
