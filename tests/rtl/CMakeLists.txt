# Tests of the Verilog RTL under Verilator: one GoogleTest binary per
# tests/rtl/test_rtl_*.cpp, and the lint gate over every top module in rtl/.
find_package(GTest REQUIRED)
include(GoogleTest)

# Every back end, the RTL ones too, registered before main() (an OBJECT
# library linked straight into each suite, so the linker keeps its static
# initialiser).
add_library(rbcvr_rtl_test_support OBJECT rtl_support.cpp)
target_link_libraries(rbcvr_rtl_test_support PUBLIC rbcvr_test_support rbcvr_rtl)
target_compile_definitions(rbcvr_rtl_test_support PRIVATE RBCVR_HAVE_RTL=1)
rbcvr_warnings(rbcvr_rtl_test_support)

file(GLOB RBCVR_RTL_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_rtl_*.cpp)
foreach(src ${RBCVR_RTL_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE rbcvr_test_support rbcvr_rtl_test_support rbcvr_rtl GTest::gtest_main)
  rbcvr_warnings(${name})
  add_dependencies(${name} rbcvr)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS rtl)
endforeach()

# The lint gate: verilator --lint-only -Wall and Yosys hierarchy -check on each
# top module found under rtl/; any warning fails it.
find_program(RBCVR_BASH bash REQUIRED)
add_test(NAME RtlLint.AllTopsClean
  COMMAND ${RBCVR_BASH} ${PROJECT_SOURCE_DIR}/scripts/lint_rtl.sh ${PROJECT_SOURCE_DIR}/rtl)
set_tests_properties(RtlLint.AllTopsClean PROPERTIES LABELS rtl TIMEOUT 300)

# Benchmarks of the whole RTL card (co-simulation speed, modeled frame times):
# one Google Benchmark program per tests/rtl/bench_rtl*.cpp.
if(RBCVR_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB RBCVR_RTL_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_rtl*.cpp)
  foreach(src ${RBCVR_RTL_BENCH_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE rbcvr_test_support rbcvr_rtl_test_support rbcvr_rtl benchmark::benchmark_main)
    rbcvr_warnings(${name})
  endforeach()
endif()
