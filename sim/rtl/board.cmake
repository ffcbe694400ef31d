# The board (rtl/board, rbcvr_board: the PCI device, the cache device and
# the VU devices wired as docs/board.md has them) on its bench with the two
# weight PROMs (sim/rtl/verilog/rbcvr_board_bench) verilated into rbcvr_rtl
# twice: two VUs (Vrbcvr_board) and one (Vrbcvr_board1, -GVUS=1).
# RBCVR_OBSERVE gives the cache device its lookup outputs, which are no pins
# of the real device. Included by sim/rtl/CMakeLists.txt.
set(RBCVR_RTL_BOARD_DIRS
  ${PROJECT_SOURCE_DIR}/rtl/board ${PROJECT_SOURCE_DIR}/rtl/lib
  ${PROJECT_SOURCE_DIR}/rtl/vu ${PROJECT_SOURCE_DIR}/rtl/vu_fit
  ${PROJECT_SOURCE_DIR}/rtl/cache ${PROJECT_SOURCE_DIR}/rtl/pci ${PROJECT_SOURCE_DIR}/rtl/top
  ${CMAKE_CURRENT_SOURCE_DIR}/verilog)
set(RBCVR_RTL_BOARD_SOURCES)
foreach(dir ${RBCVR_RTL_BOARD_DIRS})
  file(GLOB srcs CONFIGURE_DEPENDS ${dir}/*.v)
  list(APPEND RBCVR_RTL_BOARD_SOURCES ${srcs})
endforeach()
# The k+1 card's top is not below this one.
list(FILTER RBCVR_RTL_BOARD_SOURCES EXCLUDE REGEX "/rbcvr_top\\.v$")
if(NOT DEFINED RBCVR_VERILATOR_ARGS)
  set(RBCVR_VERILATOR_ARGS -Wall --x-assign unique --x-initial unique)
endif()

# RBCVR_BOARD_CACHE_DEFINES builds both board models with other settings of
# the cache device, e.g. "+define+RBCVR_CACHE_FILL_QUEUE=1" for the fill queue
# or also "+define+RBCVR_CACHE_SHORT_TAG=1" for 16-bit tags (docs/rtl_cache.md,
# "Fill queue"; rtl/board/rbcvr_board.v). Empty: the board as it is.
set(RBCVR_BOARD_CACHE_DEFINES "" CACHE STRING "Verilator defines for the board's cache device (measurements)")
foreach(cfg "Vrbcvr_board;2" "Vrbcvr_board1;1")
  list(GET cfg 0 prefix)
  list(GET cfg 1 vus)
  verilate(rbcvr_rtl
    SOURCES ${RBCVR_RTL_BOARD_SOURCES}
    INCLUDE_DIRS ${RBCVR_RTL_BOARD_DIRS}
    TOP_MODULE rbcvr_board_bench
    PREFIX ${prefix}
    TRACE_FST
    VERILATOR_ARGS ${RBCVR_VERILATOR_ARGS} -GVUS=${vus} -DRBCVR_OBSERVE --timescale 1ns/1ps ${RBCVR_BOARD_CACHE_DEFINES}
    OPT_FAST -O2
    OPT_SLOW -O1
    OPT_GLOBAL -O2)
endforeach()
