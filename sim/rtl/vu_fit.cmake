# The 30 ns VU (rtl/vu_fit, top rbcvr_vu_fit; docs/area.md "Beside the paper")
# verilated into rbcvr_rtl twice: without the statistics counters, as it is
# measured for the XC4013 (Vrbcvr_vu_fit, Stats=0), and with them
# (Vrbcvr_vu_fit_stats, Stats=1), so every result field can be compared; and
# with the record counters only, visited and empty (Vrbcvr_vu_fit_record,
# Stats=2: the board's VU), for the lockstep against hls::VuFit<2>.
# It reuses modules of rtl/vu, so both directories are on the paths.
# Included by sim/rtl/CMakeLists.txt.
if(NOT DEFINED RBCVR_RTL_VU_DIR)
  set(RBCVR_RTL_VU_DIR ${PROJECT_SOURCE_DIR}/rtl/vu)
endif()
set(RBCVR_RTL_VU_FIT_DIR ${PROJECT_SOURCE_DIR}/rtl/vu_fit CACHE PATH "Verilog sources of rbcvr_vu_fit")
file(GLOB RBCVR_RTL_VU_FIT_SOURCES CONFIGURE_DEPENDS ${RBCVR_RTL_VU_FIT_DIR}/*.v ${RBCVR_RTL_VU_DIR}/*.v)
foreach(cfg "Vrbcvr_vu_fit;0" "Vrbcvr_vu_fit_stats;1" "Vrbcvr_vu_fit_record;2")
  list(GET cfg 0 prefix)
  list(GET cfg 1 stats)
  rbcvr_verilate(PREFIX ${prefix} TOP rbcvr_vu_fit TRACE
    SOURCES ${RBCVR_RTL_VU_FIT_SOURCES}
    INCLUDE_DIRS ${RBCVR_RTL_VU_FIT_DIR} ${RBCVR_RTL_VU_DIR}
    ARGS -GStats=${stats})
endforeach()
