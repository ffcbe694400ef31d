# The docs' commands: every command line of README.md and docs/*.md is
# parsed by the tool it invokes (rbcvr under RBCVR_PARSE_ONLY, scripts and
# build targets looked up), and the README's cheap walk-through lines run for
# real, so a renamed option or script fails CI (tests/docs/test_doc_commands.py).
find_program(RBCVR_DOC_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT RBCVR_DOC_PYTHON)
  find_program(RBCVR_DOC_PYTHON NAMES python3)
endif()
add_test(NAME doc_commands
  COMMAND ${RBCVR_DOC_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_doc_commands.py --run
          --source ${PROJECT_SOURCE_DIR} --cli $<TARGET_FILE:rbcvr> --build ${PROJECT_BINARY_DIR})
set_tests_properties(doc_commands PROPERTIES LABELS docs TIMEOUT 600)
# The checker fails on a page with a stale option, script, synopsis option and
# inline subcommand, each named with its file and line.
add_test(NAME doc_commands_planted
  COMMAND sh -c "out=$(\"$0\" \"$1\" --source \"$2\" --cli \"$3\" \"$4\" 2>&1); s=$?; echo \"$out\"; test $s -eq 1 && echo \"$out\" | grep -q 'stale.md:4: .*no-such-option' && echo \"$out\" | grep -q 'stale.md:5: no file scripts/no_such_script.sh' && echo \"$out\" | grep -q 'stale.md:6: .rbcvr table1. has no option --rbc' && echo \"$out\" | grep -q 'stale.md:9: .*no subcommand frobnicate' && echo \"$out\" | grep -q 'stale.md:9: .rbcvr render. has no option --colour'"
          ${RBCVR_DOC_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_doc_commands.py ${PROJECT_SOURCE_DIR}
          $<TARGET_FILE:rbcvr> ${CMAKE_CURRENT_SOURCE_DIR}/planted/stale.md)
set_tests_properties(doc_commands_planted PROPERTIES LABELS docs TIMEOUT 120)
