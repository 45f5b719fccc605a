# Command-line tests: the program run as a user runs it. Each checks an exit code and a
# pattern in the output; bad input must give exit code 2 and a one-line error.
set(EXPECT ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.sh)
set(ROTORSIM $<TARGET_FILE:rotorsim>)
function(rotorsim_cli_test name code pattern)
  add_test(NAME cli.${name} COMMAND sh ${EXPECT} ${code} "${pattern}" -- ${ROTORSIM} ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES TIMEOUT 120)
endfunction()

rotorsim_cli_test(help 0 "film" --help)
