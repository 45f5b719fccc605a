# Command-line tests: the program run as a user runs it. Each checks an exit code and a
# pattern in the output; bad input must give exit code 2 and a one-line error.
set(EXPECT ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.sh)
set(ROTORSIM $<TARGET_FILE:rotorsim>)
function(rotorsim_cli_test name code pattern)
  add_test(NAME cli.${name} COMMAND sh ${EXPECT} ${code} "${pattern}" -- ${ROTORSIM} ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES TIMEOUT 120)
endfunction()

rotorsim_cli_test(help 0 "film" --help)

# rotorsim film: the bearing calculator.
rotorsim_cli_test(film.default 0 "\"load_N\"" film --json)
rotorsim_cli_test(film.json_keys 0 "torque_outer_Nm.*|lubricant_fraction_min" film --json --grid 32x8)
rotorsim_cli_test(film.load_search 0 "\"load_N\": 50\\.0" film --json --load 50 --grid 32x8)
rotorsim_cli_test(film.negative_clearance 2 "--clearance = -1e-06: must be" film --clearance -1e-6)
rotorsim_cli_test(film.eccentricity_one 2 "--eccentricity = 1: must be in \\[0, 1\\)" film --eccentricity 1)
rotorsim_cli_test(film.unknown_model 2 "--model = gumbel: must be one of" film --model gumbel)
rotorsim_cli_test(film.grid_too_small 2 "--grid = 4x1: must be NPHIxNZ" film --grid 4x1)
rotorsim_cli_test(film.grid_garbage 2 "--grid = 64by16" film --grid 64by16)
rotorsim_cli_test(film.not_a_number 2 "eccentricity" film --eccentricity half)
