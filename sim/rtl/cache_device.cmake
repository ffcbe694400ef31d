# The board's cache device (rtl/board/rbcvr_cache_device.v with the board's
# cache controller of rtl/cache and the TBUF multiplexer of rtl/lib)
# verilated alone into rbcvr_rtl as Vrbcvr_cache_device, with its observation
# outputs (RBCVR_OBSERVE), for tests/rtl/test_rtl_cache_device.cpp. Included
# by sim/rtl/CMakeLists.txt.
# RBCVR_RTL_CACHE_DEVICE_DIR and RBCVR_RTL_BOARD_CACHE_DIR verilate other
# copies of the device and of rtl/cache (a planted fault; docs/rtl_cache.md).
set(RBCVR_RTL_CACHE_DEVICE_DIR ${PROJECT_SOURCE_DIR}/rtl/board CACHE PATH "directory of rbcvr_cache_device.v")
set(RBCVR_RTL_BOARD_CACHE_DIR ${PROJECT_SOURCE_DIR}/rtl/cache CACHE PATH "Verilog sources of rbcvr_board_cache_ctrl")
file(GLOB RBCVR_RTL_BOARD_CACHE_SOURCES CONFIGURE_DEPENDS
  ${RBCVR_RTL_BOARD_CACHE_DIR}/*.v ${PROJECT_SOURCE_DIR}/rtl/lib/*.v)
verilate(rbcvr_rtl
  SOURCES ${RBCVR_RTL_CACHE_DEVICE_DIR}/rbcvr_cache_device.v ${RBCVR_RTL_BOARD_CACHE_SOURCES}
  INCLUDE_DIRS ${PROJECT_SOURCE_DIR}/rtl/vu ${RBCVR_RTL_BOARD_CACHE_DIR} ${PROJECT_SOURCE_DIR}/rtl/lib
  TOP_MODULE rbcvr_cache_device
  PREFIX Vrbcvr_cache_device
  VERILATOR_ARGS ${RBCVR_VERILATOR_ARGS} +define+RBCVR_OBSERVE
  OPT_FAST -O2
  OPT_SLOW -O1
  OPT_GLOBAL -O2)
# The 16-bit-tag variant (ShortTag = 1: exact per MDRP, swept on every MDRP
# write), measured beside the contract's 22-bit tags and tested against the
# model swept the same way.
verilate(rbcvr_rtl
  SOURCES ${RBCVR_RTL_CACHE_DEVICE_DIR}/rbcvr_cache_device.v ${RBCVR_RTL_BOARD_CACHE_SOURCES}
  INCLUDE_DIRS ${PROJECT_SOURCE_DIR}/rtl/vu ${RBCVR_RTL_BOARD_CACHE_DIR} ${PROJECT_SOURCE_DIR}/rtl/lib
  TOP_MODULE rbcvr_cache_device
  PREFIX Vrbcvr_cache_device_short
  VERILATOR_ARGS ${RBCVR_VERILATOR_ARGS} +define+RBCVR_OBSERVE -GShortTag=1
  OPT_FAST -O2
  OPT_SLOW -O1
  OPT_GLOBAL -O2)
# The paper's controller (HitUnderMiss = 0: one request from take to answer),
# the board's alternative to hit-under-miss, run through the same suite.
verilate(rbcvr_rtl
  SOURCES ${RBCVR_RTL_CACHE_DEVICE_DIR}/rbcvr_cache_device.v ${RBCVR_RTL_BOARD_CACHE_SOURCES}
  INCLUDE_DIRS ${PROJECT_SOURCE_DIR}/rtl/vu ${RBCVR_RTL_BOARD_CACHE_DIR} ${PROJECT_SOURCE_DIR}/rtl/lib
  TOP_MODULE rbcvr_cache_device
  PREFIX Vrbcvr_cache_device_serial
  VERILATOR_ARGS ${RBCVR_VERILATOR_ARGS} +define+RBCVR_OBSERVE -GHitUnderMiss=0
  OPT_FAST -O2
  OPT_SLOW -O1
  OPT_GLOBAL -O2)
# The fill queue (FillQueue = 1: a second miss decided under a fill, its fill
# requested so that the PCI master starts it as the first ends), run through
# the same suite.
verilate(rbcvr_rtl
  SOURCES ${RBCVR_RTL_CACHE_DEVICE_DIR}/rbcvr_cache_device.v ${RBCVR_RTL_BOARD_CACHE_SOURCES}
  INCLUDE_DIRS ${PROJECT_SOURCE_DIR}/rtl/vu ${RBCVR_RTL_BOARD_CACHE_DIR} ${PROJECT_SOURCE_DIR}/rtl/lib
  TOP_MODULE rbcvr_cache_device
  PREFIX Vrbcvr_cache_device_fillq
  VERILATOR_ARGS ${RBCVR_VERILATOR_ARGS} +define+RBCVR_OBSERVE -GFillQueue=1
  OPT_FAST -O2
  OPT_SLOW -O1
  OPT_GLOBAL -O2)
