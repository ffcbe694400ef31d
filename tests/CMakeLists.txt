find_package(GTest REQUIRED)
include(GoogleTest)

# The suites' shared fixtures, compiled once: an OBJECT library, so that
# every suite links all of it (and its backend registration) whole.
add_library(rbcvr_test_support OBJECT support.cpp)
target_link_libraries(rbcvr_test_support PUBLIC rbcvr_sim_hls rbcvr_preprocess rbcvr_ref rbcvr_perf rbcvr_study
  GTest::gtest nlohmann_json::nlohmann_json NIFTI::niftiio)
target_compile_definitions(rbcvr_test_support PUBLIC
  RBCVR_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  RBCVR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RBCVR_BINARY_DIR="${PROJECT_BINARY_DIR}"
  RBCVR_LAYERS_FILE="${RBCVR_LAYERS_FILE}"
  RBCVR_CLI="$<TARGET_FILE:rbcvr>")
rbcvr_warnings(rbcvr_test_support)

# One GoogleTest binary per suite file, so a suite can be run on its own.
file(GLOB RBCVR_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${RBCVR_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE rbcvr_test_support GTest::gtest_main)
  rbcvr_warnings(${name})
  add_dependencies(${name} rbcvr)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()

if(RBCVR_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB RBCVR_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_*.cpp)
  foreach(src ${RBCVR_BENCH_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE rbcvr_test_support benchmark::benchmark_main)
    rbcvr_warnings(${name})
  endforeach()
endif()

add_subdirectory(view)  # rbcvr view: the page's data, and the page in chromium (label view)
# The same commands on two MPI ranks (registered only with MPI and mpirun).
add_subdirectory(scale)
add_subdirectory(docs)
add_subdirectory(regmap)
# Formal proofs of the PCI master and the element arbiter (scripts/formal.sh).
add_subdirectory(formal)
