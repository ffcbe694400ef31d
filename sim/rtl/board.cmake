# The board (rtl/board, rbcvr_board: the PCI device, the cache device and
# the VU devices wired as docs/board.md has them) on its bench with the two
# weight PROMs (sim/rtl/verilog/rbcvr_board_bench) verilated into rbcvr_rtl
# three times: two VUs (Vrbcvr_board), one (Vrbcvr_board1, -GNumVus=1), and two
# with the fill-queue cache device (Vrbcvr_board_fq).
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

# The board as it is, with two VUs and with one, and the board whose cache
# device has the fill queue with 16-bit tags (CacheFillQueue = 1,
# CacheShortTag = 1: docs/rtl_cache.md, "Fill queue"), two VUs, which
# RtlSystemOptions::fill_queue runs.
foreach(cfg "Vrbcvr_board;2;" "Vrbcvr_board1;1;" "Vrbcvr_board_fq;2;+define+RBCVR_CACHE_FILL_QUEUE=1 +define+RBCVR_CACHE_SHORT_TAG=1")
  list(GET cfg 0 prefix)
  list(GET cfg 1 vus)
  list(GET cfg 2 defines)
  separate_arguments(defines)
  rbcvr_verilate(PREFIX ${prefix} TOP rbcvr_board_bench TRACE FAST
    SOURCES ${RBCVR_RTL_BOARD_SOURCES}
    INCLUDE_DIRS ${RBCVR_RTL_BOARD_DIRS}
    ARGS -GNumVus=${vus} -DRBCVR_OBSERVE --timescale 1ns/1ps ${defines})
endforeach()
