# The Verilog RTL under Verilator: one static library, rbcvr_rtl, holding the
# verilated models (each an rbcvr_verilate() call into this target) and the C++
# harness around them (every sim/rtl/*.cpp).
find_package(verilator REQUIRED HINTS $ENV{VERILATOR_ROOT} /usr/share/verilator)

file(GLOB RBCVR_RTL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rbcvr_rtl STATIC ${RBCVR_RTL_SOURCES})
# Includes by path from the repository root ("hls/vu.hpp", "sim/rtl/rtl_vu.hpp").
target_include_directories(rbcvr_rtl PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rbcvr_rtl PUBLIC rbcvr_sim_hls rbcvr_sim_pci)
rbcvr_warnings(rbcvr_rtl)
# The board's PROMs load the generator's image at run time (prom_image.hpp).
target_compile_definitions(rbcvr_rtl PRIVATE RBCVR_WEIGHTS_HEX="${RBCVR_WEIGHTS_HEX}")
add_dependencies(rbcvr_rtl weight_prom regmap)
target_compile_options(rbcvr_rtl PRIVATE -Wno-unknown-pragmas)

# Every module of the unit (rbcvr_vu_pkg.vh is found through INCLUDE_DIRS,
# and Verilator's dependency list makes a change to it re-verilate).
# RBCVR_RTL_VU_DIR verilates another copy of the unit instead (a planted
# fault, to see which tests catch it; docs/rtl_vu.md).
set(RBCVR_RTL_VU_DIR ${PROJECT_SOURCE_DIR}/rtl/vu CACHE PATH "Verilog sources of rbcvr_vu")
file(GLOB RBCVR_RTL_VU_SOURCES CONFIGURE_DEPENDS ${RBCVR_RTL_VU_DIR}/*.v)
# --x-assign/--x-initial unique: X assignments and initial values come from
# the context's randReset(), so a test with randReset(2) starts every register
# (and the un-reset SRAM) at random, and a missing reset shows up.
set(RBCVR_VERILATOR_ARGS -Wall --x-assign unique --x-initial unique)
# RBCVR_COVERAGE (scripts/coverage.sh): every model with line and user
# coverage (the functional cover points of rtl/formal/rbcvr_*_cover.v, bound
# into the units they watch by rtl/formal/rbcvr_cover_binds.v; neither is
# seen by synthesis). Toggle coverage is left out: it multiplies the
# generated code of the board models and says nothing the cover points and
# line coverage do not. The harness writes each context's counts when it is
# destroyed (coverage_dump.hpp).
option(RBCVR_COVERAGE "Verilate every model with line and user coverage" OFF)
file(GLOB RBCVR_COVER_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/rtl/formal/rbcvr_*_cover.v)
list(APPEND RBCVR_COVER_SOURCES ${PROJECT_SOURCE_DIR}/rtl/formal/rbcvr_cover_binds.v)
if(RBCVR_COVERAGE)
  target_compile_definitions(rbcvr_rtl PUBLIC RBCVR_COVERAGE_DUMP)
endif()

# The models that co-simulate whole frames (rbcvr_verilate(... FAST)) can be
# compiled with a profile of their own eval (gcc's -fprofile-use), which
# makes the board's co-simulation 12-18 % faster (docs/rtl.md, "Co-simulation
# speed"; measured: -march=native, -mtune, -O3, -Os and clang do not pay).
# Two builds: "generate" instruments them, a run writes the profile into
# build/pgo, "use" compiles with it (scripts/pgo_board.sh does all three).
# The profile changes only the code's layout and branches: the same results
# bit for bit. "" (the default): no profile.
set(RBCVR_VERILATED_PGO "" CACHE STRING "Profile-guided build of the FAST verilated models: '', generate or use")
set(RBCVR_VERILATED_PGO_DIR ${CMAKE_BINARY_DIR}/pgo)
if(RBCVR_VERILATED_PGO STREQUAL "generate")
  set(RBCVR_PGO_FLAGS -fprofile-generate -fprofile-update=single -fprofile-dir=${RBCVR_VERILATED_PGO_DIR})
  target_link_libraries(rbcvr_rtl PUBLIC gcov)
elseif(RBCVR_VERILATED_PGO STREQUAL "use")
  set(RBCVR_PGO_FLAGS -fprofile-use -fprofile-dir=${RBCVR_VERILATED_PGO_DIR} -fprofile-partial-training
      -Wno-missing-profile)
elseif(NOT RBCVR_VERILATED_PGO STREQUAL "")
  message(FATAL_ERROR "RBCVR_VERILATED_PGO is '${RBCVR_VERILATED_PGO}': '', generate or use")
endif()

# rbcvr_verilate(PREFIX name TOP module SOURCES ... [INCLUDE_DIRS ...]
#                [ARGS ...] [TRACE] [FAST]): one Verilator model into rbcvr_rtl,
# with the flags every model shares (RBCVR_VERILATOR_ARGS, the optimisation
# levels, coverage and the cover modules when RBCVR_COVERAGE is on). ARGS are
# this model's own parameters and defines; TRACE gives it an FST trace; FAST
# marks a model that runs whole frames (RBCVR_VERILATED_PGO).
function(rbcvr_verilate)
  cmake_parse_arguments(V "TRACE;FAST" "PREFIX;TOP" "SOURCES;INCLUDE_DIRS;ARGS" ${ARGN})
  set(opt_fast -O2)
  if(V_FAST)
    list(APPEND opt_fast ${RBCVR_PGO_FLAGS})
  endif()
  set(extra)
  if(V_TRACE)
    list(APPEND extra TRACE_FST)
  endif()
  set(cover_args)
  set(cover_sources)
  if(RBCVR_COVERAGE)
    set(cover_args --coverage-line --coverage-user +define+RBCVR_COVER)
    set(cover_sources ${RBCVR_COVER_SOURCES})
  endif()
  verilate(rbcvr_rtl
    SOURCES ${V_SOURCES} ${cover_sources}
    INCLUDE_DIRS ${V_INCLUDE_DIRS}
    TOP_MODULE ${V_TOP}
    PREFIX ${V_PREFIX}
    ${extra}
    VERILATOR_ARGS ${RBCVR_VERILATOR_ARGS} ${V_ARGS} ${cover_args}
    OPT_FAST ${opt_fast}
    OPT_SLOW -O1
    OPT_GLOBAL -O2)
endfunction()

rbcvr_verilate(PREFIX Vrbcvr_vu TOP rbcvr_vu TRACE
  SOURCES ${RBCVR_RTL_VU_SOURCES}
  INCLUDE_DIRS ${RBCVR_RTL_VU_DIR})

# Other units verilated into the same library (sim/rtl/pci.cmake, top.cmake, ...).
file(GLOB RBCVR_RTL_EXTRA CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(extra ${RBCVR_RTL_EXTRA})
  include(${extra})
endforeach()

# Verilator's headers are system headers for the harness's own warnings.
target_include_directories(rbcvr_rtl SYSTEM PUBLIC ${VERILATOR_ROOT}/include ${VERILATOR_ROOT}/include/vltstd)

# Verilator's generated code and runtime are not ours to warn about: keep them
# quiet (and out of any -Werror) whatever verilate() call added them.
get_target_property(rbcvr_rtl_all_sources rbcvr_rtl SOURCES)
foreach(src ${rbcvr_rtl_all_sources})
  if(src MATCHES "\\.dir/V[^/]*\\.cpp$" OR src MATCHES "^${VERILATOR_ROOT}/")
    set_property(SOURCE ${src} APPEND PROPERTY COMPILE_OPTIONS -w)
  endif()
endforeach()
