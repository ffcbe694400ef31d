# The MPI runs (docs/scale.md): two ranks against one process, byte
# for byte, and ranks that fail or die. Registered only when rbcvr is built
# with MPI and mpirun is installed; each case takes seconds.
# The layer in one process: built and run with or without MPI.
add_executable(test_work_queue test_work_queue.cpp)
target_link_libraries(test_work_queue PRIVATE rbcvr_scale GTest::gtest_main)
rbcvr_warnings(test_work_queue)
gtest_discover_tests(test_work_queue DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 60)

find_program(RBCVR_MPIRUN NAMES mpirun mpiexec)
if(NOT RBCVR_HAVE_MPI OR NOT RBCVR_MPIRUN)
  message(STATUS "tests/scale: MPI or mpirun not found, the MPI tests are not registered")
  return()
endif()
set(cases sweep_same sweep_point_fails sweep_rank_dies render_golden_same render_hls_system_same render_rank_dies)
if(TARGET rbcvr_rtl)
  list(APPEND cases regress_same regress_failure_named)
endif()
foreach(c ${cases})
  add_test(NAME scale_${c} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scale_test.sh ${c})
  set_tests_properties(scale_${c} PROPERTIES TIMEOUT 120
    ENVIRONMENT "RBCVR=$<TARGET_FILE:rbcvr>;MPIRUN=${RBCVR_MPIRUN};SRC=${PROJECT_SOURCE_DIR};WORK=${CMAKE_CURRENT_BINARY_DIR}/work_${c}")
endforeach()
