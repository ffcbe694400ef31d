# The one register map: the committed generated files match the spec, a
# changed spec reaches both the C++ and the Verilog, a bad spec is refused.
if(RBCVR_BUILD_RTL)
  add_test(NAME regmap
    COMMAND ${RBCVR_REGMAP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/regmap_test.py ${PROJECT_SOURCE_DIR} ${CMAKE_CXX_COMPILER})
  set_tests_properties(regmap PROPERTIES LABELS regmap TIMEOUT 120)
endif()
