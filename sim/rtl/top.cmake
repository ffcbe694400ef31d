# The whole card (rtl/top, top rbcvr_top: PCI unit, cache controller,
# arbiter, VUs) verilated into rbcvr_rtl three times: two VUs with the
# paper's cache controller, one request at a time (Vrbcvr_top), two VUs with
# the hit-under-miss one (Vrbcvr_top_hum, -GHitUnderMiss=1) and one VU
# (Vrbcvr_top1, -GNumVus=1); and the cache controller alone in both kinds
# (Vrbcvr_cache_ctrl, Vrbcvr_cache_ctrl_hum) for its own suite. Included by
# sim/rtl/CMakeLists.txt.
# The VU and PCI sources come from the same (cache) directories as their own
# models, so a planted fault there reaches the whole card too.
if(NOT DEFINED RBCVR_RTL_VU_DIR)
  set(RBCVR_RTL_VU_DIR ${PROJECT_SOURCE_DIR}/rtl/vu)
endif()
if(NOT DEFINED RBCVR_RTL_PCI_DIR)
  set(RBCVR_RTL_PCI_DIR ${PROJECT_SOURCE_DIR}/rtl/pci)
endif()
# RBCVR_RTL_CACHE_DIR and RBCVR_RTL_TOP_DIR verilate other copies of the
# cache controller and the top (a planted fault; docs/rtl.md).
set(RBCVR_RTL_CACHE_DIR ${PROJECT_SOURCE_DIR}/rtl/cache CACHE PATH "Verilog sources of rbcvr_cache_ctrl")
set(RBCVR_RTL_TOP_DIR ${PROJECT_SOURCE_DIR}/rtl/top CACHE PATH "Verilog sources of rbcvr_top")
set(RBCVR_RTL_TOP_DIRS ${RBCVR_RTL_VU_DIR} ${RBCVR_RTL_PCI_DIR} ${RBCVR_RTL_CACHE_DIR} ${RBCVR_RTL_TOP_DIR}
  ${PROJECT_SOURCE_DIR}/rtl/lib)
set(RBCVR_RTL_TOP_SOURCES)
foreach(dir ${RBCVR_RTL_TOP_DIRS})
  file(GLOB srcs CONFIGURE_DEPENDS ${dir}/*.v)
  list(APPEND RBCVR_RTL_TOP_SOURCES ${srcs})
endforeach()
file(GLOB RBCVR_RTL_CACHE_SOURCES CONFIGURE_DEPENDS ${RBCVR_RTL_CACHE_DIR}/*.v)

foreach(cfg "Vrbcvr_top;2;0" "Vrbcvr_top_hum;2;1" "Vrbcvr_top1;1;0")
  list(GET cfg 0 prefix)
  list(GET cfg 1 vus)
  list(GET cfg 2 hum)
  rbcvr_verilate(PREFIX ${prefix} TOP rbcvr_top TRACE
    SOURCES ${RBCVR_RTL_TOP_SOURCES}
    INCLUDE_DIRS ${RBCVR_RTL_TOP_DIRS}
    ARGS -GNumVus=${vus} -GHitUnderMiss=${hum} --timescale 1ns/1ps)
endforeach()

foreach(cfg "Vrbcvr_cache_ctrl;0" "Vrbcvr_cache_ctrl_hum;1")
  list(GET cfg 0 prefix)
  list(GET cfg 1 hum)
  rbcvr_verilate(PREFIX ${prefix} TOP rbcvr_cache_ctrl
    SOURCES ${RBCVR_RTL_CACHE_SOURCES}
    INCLUDE_DIRS ${RBCVR_RTL_CACHE_DIR}
    ARGS -GHitUnderMiss=${hum})
endforeach()
