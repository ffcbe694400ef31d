find_package(GTest REQUIRED)
include(GoogleTest)

# One GoogleTest binary per suite file, so a suite can be run on its own.
file(GLOB RBCVR_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${RBCVR_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src} support.cpp)
  target_link_libraries(${name} PRIVATE rbcvr_host ${RBCVR_HLS_LIB} GTest::gtest_main
    nlohmann_json::nlohmann_json NIFTI::niftiio)
  target_compile_definitions(${name} PRIVATE
    RBCVR_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
    RBCVR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    RBCVR_BINARY_DIR="${PROJECT_BINARY_DIR}"
    RBCVR_CLI="$<TARGET_FILE:rbcvr>")
  add_dependencies(${name} rbcvr)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()

if(RBCVR_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB RBCVR_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_*.cpp)
  foreach(src ${RBCVR_BENCH_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src} support.cpp)
    target_link_libraries(${name} PRIVATE rbcvr_host ${RBCVR_HLS_LIB} benchmark::benchmark_main)
    target_compile_definitions(${name} PRIVATE RBCVR_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  endforeach()
endif()
