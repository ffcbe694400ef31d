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
# Each variant is the device with one parameter set, run through the same
# suite:
#   Vrbcvr_cache_device         the board's default (hit-under-miss, 22-bit tags);
#   Vrbcvr_cache_device_short   16-bit tags (ShortTag = 1: exact per MDRP, swept
#                               on every MDRP write), tested against the model
#                               swept the same way;
#   Vrbcvr_cache_device_serial  the paper's controller (HitUnderMiss = 0: one
#                               request from take to answer);
#   Vrbcvr_cache_device_fillq   the fill queue (FillQueue = 1: a second miss
#                               decided under a fill, its fill requested so
#                               that the PCI master starts it as the first ends).
foreach(cfg "Vrbcvr_cache_device;" "Vrbcvr_cache_device_short;-GShortTag=1"
            "Vrbcvr_cache_device_serial;-GHitUnderMiss=0" "Vrbcvr_cache_device_fillq;-GFillQueue=1")
  list(GET cfg 0 prefix)
  list(GET cfg 1 param)
  rbcvr_verilate(PREFIX ${prefix} TOP rbcvr_cache_device
    SOURCES ${RBCVR_RTL_CACHE_DEVICE_DIR}/rbcvr_cache_device.v ${RBCVR_RTL_BOARD_CACHE_SOURCES}
    INCLUDE_DIRS ${PROJECT_SOURCE_DIR}/rtl/vu ${PROJECT_SOURCE_DIR}/rtl/pci ${RBCVR_RTL_BOARD_CACHE_DIR} ${PROJECT_SOURCE_DIR}/rtl/lib
    ARGS +define+RBCVR_OBSERVE ${param})
endforeach()
