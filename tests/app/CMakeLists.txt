# Command-line tests: the program run as a user runs it. Each checks an exit code and a
# pattern in the output; bad input must give exit code 2 and a one-line error.
set(EXPECT ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.sh)
set(ROTORSIM $<TARGET_FILE:rotorsim>)
function(rotorsim_cli_test name code pattern)
  add_test(NAME cli.${name} COMMAND sh ${EXPECT} ${code} "${pattern}" -- ${ROTORSIM} ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES TIMEOUT 120)
endfunction()

# Variants of the paper rotor's config (assets/paper_rotor.toml) with one text replaced: the
# line numbers stay those of the original.
set(VARIANTS ${CMAKE_CURRENT_BINARY_DIR}/variants)
file(READ ${PROJECT_SOURCE_DIR}/assets/paper_rotor.toml PAPER_ROTOR_TOML)
function(rotorsim_config_variant name from to)
  string(FIND "${PAPER_ROTOR_TOML}" "${from}" at)
  if(at LESS 0)
    message(FATAL_ERROR "config variant ${name}: '${from}' not in assets/paper_rotor.toml")
  endif()
  string(REPLACE "${from}" "${to}" text "${PAPER_ROTOR_TOML}")
  file(WRITE ${VARIANTS}/${name}.toml "${text}")
endfunction()
# `rotorsim model` on such a variant is refused: exit 2, one line matching PATTERN.
function(rotorsim_model_variant_test test name from to pattern)
  rotorsim_config_variant(${name} "${from}" "${to}")
  rotorsim_cli_test(${test} 2 "${pattern}" model ${VARIANTS}/${name}.toml)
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

# Every number option must be finite and every text option non-empty (app/OptionChecks.h):
# CLI11 reads nan and inf as doubles, and a NaN passes any `x > 0` test as "not given".
foreach(case "film.nan_load_angle|--load-angle|nan|film --load 50 --load-angle nan"
             "film.nan_groove_angle|--groove-angle|nan|film --groove-angle nan"
             "film.inf_supply_pressure|--supply-pressure|inf|film --supply-pressure inf"
             "film.nan_load|--load|nan|film --load nan"
             "render.nan_dpi|--dpi|nan|render --dpi nan --out x.png"
             "render.nan_width|--width-mm|nan|render --width-mm nan --out x.png"
             "render.nan_height|--height-mm|-nan|render --height-mm -nan --out x.png"
             "render.nan_time|--time|nan|render --time nan --out x.png"
             "render.inf_film_length|--film-length|inf|render --film-length inf --out x.png"
             "run.nan_slowdown|--slowdown|nan|run --slowdown nan --out run_bad"
             "compare.nan_threshold|--threshold|nan|compare a.png b.png --threshold nan"
             "modes.nan_speed|--speed|nan|modes --speed nan")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 option)
  list(GET parts 2 value)
  list(GET parts 3 command)
  separate_arguments(args UNIX_COMMAND "${command}")
  rotorsim_cli_test(${name} 2 "${option}: '${value}' is not a finite number" ${args})
endforeach()
# CMake drops empty arguments: the empty value goes through sh -c.
add_test(NAME cli.run.empty_model COMMAND sh ${EXPECT} 2 "--model: an empty value \\(''\\) is not allowed" --
         sh -c "${ROTORSIM} run --model '' --out run_bad")
add_test(NAME cli.film.empty_png COMMAND sh ${EXPECT} 2 "--png: an empty value" -- sh -c "${ROTORSIM} film --png ''")

# rotorsim model / modes: the rotor model (core/rotor, core/config/RotorConfig).
set(ROTOR_CONFIGS ${PROJECT_SOURCE_DIR}/tests/core/rotor/configs)
rotorsim_cli_test(model.default 0 "total mass \\[g\\] +101\\.0" model)
rotorsim_cli_test(model.json 0 "\"polar_inertia_kg_m2\"" model --json)
# The report says what is true: inherited and derived values are not "default", no damping
# ratio without damping, a 104 kg rotor in kg, linear supports without the pinned load share.
add_test(NAME cli.model.report_says_what_is_true COMMAND sh -c
  "out=$(${ROTORSIM} model ${CMAKE_CURRENT_SOURCE_DIR}/configs/heavy_rotor_report.toml) || exit 1; echo \"$out\";
   echo \"$out\" | grep -Eq 'total mass \\[kg\\] +104' &&
   echo \"$out\" | grep -q 'shaft\\[0\\]\\.youngs_modulus_GPa = 210 \\[GPa\\] (from \\[material\\])' &&
   ! echo \"$out\" | grep -q 'damping\\.ratio' && ! echo \"$out\" | grep -q 'pinned' && ! echo \"$out\" | grep -q -- '-0\\.0'")
# film --coefficients: the eight coefficients in JSON, and every supply feature named.
rotorsim_cli_test(film.coefficients_json 0 "\"damping_N_s_m\": \\{" film --json --coefficients --grid 32x8 --load 50)
rotorsim_cli_test(film.supply_named 0 "6 holes .*1\\.5 mm at the mid-plane, 3\\.01 bar absolute, turning with the outer body" film --grid 32x8)
rotorsim_cli_test(model.bad_clearance 2 "bad_clearance.toml:[0-9]+: bearings\\[0\\]\\.inner_clearance_um = -8\\.5: must be > 0 \\[um\\]" model ${ROTOR_CONFIGS}/bad_clearance.toml)
rotorsim_cli_test(model.unknown_key 2 "unknown_key.toml:[0-9]+: bearings\\[0\\]\\.ring_widht_mm = 8\\.0: unknown key" model ${ROTOR_CONFIGS}/unknown_key.toml)
rotorsim_cli_test(model.node_outside 2 "node_outside.toml:[0-9]+: sensors\\[2\\]\\.position_mm = 150: must be in \\[0, 137\\] \\[mm\\]" model ${ROTOR_CONFIGS}/node_outside.toml)
rotorsim_cli_test(model.missing_value 2 "missing_length.toml:[0-9]+: bearings\\[0\\]\\.inner_length_mm: missing value" model ${ROTOR_CONFIGS}/missing_length.toml)
rotorsim_cli_test(model.no_file 2 "cannot open" model /nonexistent/rotor.toml)
rotorsim_cli_test(modes.json 0 "\"speeds_Hz\".*|\"whirl\": \"(forward|backward)\"" modes --speed 1000 --json)
rotorsim_cli_test(modes.rigid 0 "forward" modes --speed 0 --speed 1500 --bearings rigid)
rotorsim_cli_test(modes.campbell 0 "mode4" modes --campbell 500:1500:500 --modes 4)
rotorsim_cli_test(modes.no_speed 2 "give at least one --speed" modes)
rotorsim_cli_test(modes.bad_campbell 2 "--campbell = 9:1:1: must have" modes --campbell 9:1:1)
rotorsim_cli_test(modes.zero_speed_films 2 "film bearings need a speed > 0" modes --speed 0)

# Impossible geometry and bad names, refused at load time with file:line: key.
rotorsim_model_variant_test(model.ring_outer_diameter_below_bore ring_inside_journal "ring_outer_diameter_mm = 12.93         # D_Ra" "ring_outer_diameter_mm = 5.0           # D_Ra"
  "ring_inside_journal.toml:78: bearings\\[0\\].ring_outer_diameter_mm = 5: must be > [0-9.]+, the ring's bore \\(journal [0-9.]+ mm \\+ 2 x inner clearance\\) \\[mm\\]")
rotorsim_model_variant_test(model.hole_wider_than_film hole_wider_than_film "hole_diameter_mm = 1.5                 # assumption: docs" "hole_diameter_mm = 6.0                 # assumption: docs"
  "hole_wider_than_film.toml:82: bearings\\[0\\].hole_diameter_mm = 6: must be in \\(0, 5\\) \\[mm\\]")
rotorsim_model_variant_test(model.groove_wider_than_film groove_wider_than_film "groove_width_mm = 1.0                  # assumption: housing" "groove_width_mm = 9.0                  # assumption: housing"
  "groove_wider_than_film.toml:83: bearings\\[0\\].groove_width_mm = 9: must be in \\[0, 8\\) \\[mm\\]")
rotorsim_model_variant_test(model.element_length_in_metres element_in_metres "max_element_length_mm = 10.0 " "max_element_length_mm = 0.01 "
  "element_in_metres.toml:10: rotor.max_element_length_mm = 0.01: splits the 137 mm shaft into 1.37e\\+04 elements, more than 1000; must be >= 0.137 \\[mm\\]")
rotorsim_model_variant_test(model.element_length_1e-300 element_1e-300 "max_element_length_mm = 10.0 " "max_element_length_mm = 1e-300"
  "element_1e-300.toml:10: rotor.max_element_length_mm = 1e-300: splits the 137 mm shaft into")
rotorsim_model_variant_test(model.duplicate_bearing_name two_bearings_b1 "name = \"B2\"" "name = \"B1\""
  "two_bearings_b1.toml:89: bearings\\[1\\].name = \"B1\": the name is already used by another disk, sensor or bearing")
rotorsim_model_variant_test(model.slash_in_bearing_name slash_in_name "name = \"B1\"" "name = \"B/1\""
  "slash_in_name.toml:71: bearings\\[0\\].name = \"B/1\": must be at most 64 letters, digits, '_' or '-'")
# A speed table is the whole profile: a ramp key beside it is refused, not silently ignored.
rotorsim_model_variant_test(model.speed_table_with_duration table_with_duration "[oil]"
  "[runup]\nspeed_table = [[0.0, 1490.0], [1.0, 1490.0]]\nduration_s = 0.05\n\n[oil]"
  "table_with_duration.toml:[0-9]+: runup.duration_s: not with runup.speed_table")
rotorsim_model_variant_test(model.duplicate_sensor_name two_sensors_s1 "name = \"S2\"" "name = \"S1\""
  "two_sensors_s1.toml:56: sensors\\[1\\].name = \"S1\": the name is already used")
# Small traps: a byte order mark (Excel's "CSV UTF-8") is accepted; a directory is called one.
add_test(NAME cli.modes.temperature_table_with_utf8_bom COMMAND sh -c
  "printf '\\357\\273\\277' > bom_table.csv && cat ${PROJECT_SOURCE_DIR}/assets/temperatures_default.csv >> bom_table.csv && ${ROTORSIM} modes --speed 750 --temperatures bom_table.csv --modes 2")
rotorsim_cli_test(model.config_is_a_directory 2 "tests/app: is a directory, not a rotor config file" model ${CMAKE_CURRENT_SOURCE_DIR})
rotorsim_cli_test(modes.table_is_a_directory 2 "tests/app: is a directory, not a CSV file" modes --speed 750 --temperatures ${CMAKE_CURRENT_SOURCE_DIR})

# rotorsim thermal: the steady thermal network (core/thermal).
rotorsim_cli_test(thermal.help 0 "--from" thermal --help)
rotorsim_cli_test(thermal.bad_from 2 "thermal: --from = -5: must be > 0 \\[Hz\\]" thermal --from -5)
rotorsim_cli_test(thermal.bad_range 2 "thermal: --to = 100: must be >= --from" thermal --from 500 --to 100)
rotorsim_cli_test(thermal.bad_model 2 "--model = gumbel: must be one of" thermal --model gumbel)
rotorsim_cli_test(thermal.bad_bearing 2 "--bearing = B9: must be one of the floating-ring bearings: B1, B2" thermal --bearing B9)
rotorsim_cli_test(thermal.too_fast 2 "bearing B1 at 60000 Hz: .*cannot carry" thermal --from 60000 --to 60000)
# The table it writes is one the temperature-table reader takes (here through `modes`).
add_test(NAME cli.thermal.table_readable COMMAND sh -c
         "$<TARGET_FILE:rotorsim> thermal --from 500 --to 1000 --step 500 --out thermal_table.csv && $<TARGET_FILE:rotorsim> modes --speed 750 --temperatures thermal_table.csv --modes 2")
set_tests_properties(cli.thermal.table_readable PROPERTIES TIMEOUT 300)
# The run-up with the transient network: 50 ms run, recorded temperatures drawn by analyze.
add_test(NAME cli.run.thermal_network
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/thermal_network_run.sh ${ROTORSIM}
                 ${CMAKE_CURRENT_SOURCE_DIR}/configs/thermal_network.toml ${CMAKE_CURRENT_BINARY_DIR}/thermal_network)
set_tests_properties(cli.run.thermal_network PROPERTIES TIMEOUT 600)

# rotorsim validate journal: the paper's validation case (Sect. 2.4), coarse and short here.
rotorsim_cli_test(validate.journal_runs 0 "max_relative_difference_cycle3"
  validate journal --model elrod --model two-phase --cycles 3 --grid 32x8 --rtol 1e-3
  --out ${CMAKE_CURRENT_BINARY_DIR}/validate_journal)
# --refine: the case on successively refined levels, order and GCI per reported quantity.
rotorsim_cli_test(validate.refine_time 0 "half-sommerfeld.max_eccentricity "
  validate journal --model half-sommerfeld --cycles 1 --grid 32x8 --rtol 1e-3 --refine time --levels 3
  --out ${CMAKE_CURRENT_BINARY_DIR}/validate_journal_refine)
rotorsim_cli_test(validate.refine_unknown 2 "--refine = fine: must be none, grid or time"
  validate journal --refine fine)
rotorsim_cli_test(validate.refine_levels 2 "--levels = 5: must be in \\[2, 4\\]"
  validate journal --refine grid --levels 5)
rotorsim_cli_test(validate.refine_too_fine 2 "with --levels 3: the finest level \\(8192x64\\) must have"
  validate journal --refine grid --grid 2048x16 --levels 3)
rotorsim_cli_test(validate.unknown_model 2 "--model = gumbel: must be one of" validate journal --model gumbel)
rotorsim_cli_test(validate.zero_cycles 2 "--cycles = 0: must be in \\[1, 1000\\]" validate journal --cycles 0)
rotorsim_cli_test(validate.odd_grid 2 "--grid = 64x7: must be NPHIxNZ" validate journal --grid 64x7)
rotorsim_cli_test(validate.small_grid 2 "--grid = 8x2: must be NPHIxNZ" validate journal --grid 8x2)
rotorsim_cli_test(validate.unwritable_out 2 "--out = /proc/rotorsim: cannot create"
  validate journal --cycles 1 --grid 32x8 --out /proc/rotorsim)
rotorsim_cli_test(validate.config_file 0 "max_eccentricity_per_cycle"
  validate journal --config ${PROJECT_SOURCE_DIR}/assets/validation_journal.toml --model elrod --cycles 1
  --grid 32x8 --out ${CMAKE_CURRENT_BINARY_DIR}/validate_journal_config)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/validate_bad.toml "[oil]\nviscosity_mPa_s = -7.5\n")
rotorsim_cli_test(validate.config_bad_value 2 "validate_bad.toml:2: oil.viscosity_mPa_s = -7.5: must be in"
  validate journal --config ${CMAKE_CURRENT_BINARY_DIR}/validate_bad.toml)

# rotorsim render / compare: figures and image comparison.
set(G ${PROJECT_SOURCE_DIR}/tests/golden)
rotorsim_cli_test(render.field 0 "wrote .*cli_field.png" render --figure field --size 300x200 --dpi 72 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_field.png)
rotorsim_cli_test(render.unknown_figure 2 "--figure = pie: must be one of" render --figure pie --out x.png)
rotorsim_cli_test(render.odd_video 2 "video frame sides must be even" render --figure dashboard --size 1919x1080 --out x.png)
rotorsim_cli_test(render.missing_input 2 "no such run file" render --figure field --input /nonexistent/run.h5 --out x.png)
rotorsim_cli_test(compare.same 0 "rmse 0 .*alike" compare ${G}/field.png ${G}/field.png)
rotorsim_cli_test(compare.different 1 "different" compare ${G}/field.png ${G}/field-gauge.png)
rotorsim_cli_test(compare.sizes 1 "sizes differ" compare ${G}/field.png ${G}/dashboard.png)
rotorsim_cli_test(compare.json 1 "\"alike\": false" compare ${G}/field.png ${G}/field-gauge.png --json)
rotorsim_cli_test(compare.missing 2 "cannot open" compare ${G}/field.png /nonexistent.png)
rotorsim_cli_test(compare.not_png 2 "not a PNG file" compare ${G}/field.png ${PROJECT_SOURCE_DIR}/CMakeLists.txt)
rotorsim_cli_test(compare.bad_metric 2 "--metric = psnr" compare ${G}/field.png ${G}/field.png --metric psnr)
rotorsim_cli_test(film.png 0 "wrote .*cli_film.png" film --grid 32x8 --png ${CMAKE_CURRENT_BINARY_DIR}/cli_film.png)

# rotorsim run: the run-up. Bad input is refused before anything is computed.
set(RUN_CONFIGS ${CMAKE_CURRENT_SOURCE_DIR}/configs)
rotorsim_cli_test(run.negative_duration 2 "--duration = -1: must be > 0 and <= 1e\\+06 \\[s\\]" run --duration -1 --out ${CMAKE_CURRENT_BINARY_DIR}/run_bad)
rotorsim_cli_test(run.unknown_model 2 "--model = gumbel: must be one of" run --model gumbel --out ${CMAKE_CURRENT_BINARY_DIR}/run_bad)
rotorsim_cli_test(run.unwritable_folder 2 "--out = /proc/rotorsim: cannot create or write" run --duration 0.001 --out /proc/rotorsim)
rotorsim_cli_test(run.table_does_not_cover 2 "short_table.csv: .*3000" run ${RUN_CONFIGS}/short_table.toml --out ${CMAKE_CURRENT_BINARY_DIR}/run_bad)
rotorsim_cli_test(run.resume_nothing 2 "--resume .*: no run.h5" run --resume ${CMAKE_CURRENT_BINARY_DIR}/no_such_run)
# Huge values: a duration or interval whose sample count overflows, a value that is inf once
# converted to SI units, a squeeze velocity far outside Reynolds' equation.
rotorsim_cli_test(run.duration_1e308 2 "--duration = 1e\\+308: must be > 0 and <= 1e\\+06 \\[s\\]" run --duration 1e308 --out ${CMAKE_CURRENT_BINARY_DIR}/run_bad)
rotorsim_cli_test(run.duration_1e19 2 "--duration = 1e\\+19: must be" run --duration 1e19 --out ${CMAKE_CURRENT_BINARY_DIR}/run_bad)
rotorsim_cli_test(run.fields_every_1e308 2 "--fields-every = 1e\\+308: must be in \\(0, 1e\\+09\\] \\[ms\\]" run --fields-every 1e308 --out ${CMAKE_CURRENT_BINARY_DIR}/run_bad)
rotorsim_cli_test(film.squeeze_velocity_1e308 2 "--squeeze-velocity = 1e\\+308: must be in \\[-100, 100\\] \\[m/s\\]" film --squeeze-velocity 1e308)
rotorsim_config_variant(duration_1e308 "[oil]" "[runup]\nduration_s = 1e308\n[oil]")
rotorsim_cli_test(run.config_duration_1e308 2 "duration_1e308.toml:108: runup.duration_s = 1e\\+308: must be in \\(0, 1e\\+06\\] \\[s\\]"
  run ${VARIANTS}/duration_1e308.toml --out ${CMAKE_CURRENT_BINARY_DIR}/run_bad)
# Film threads: 0 is automatic (the rule of core/runup/RunUpSettings.h), more than 64 is refused.
rotorsim_cli_test(run.threads_negative 2 "run: --threads = -1: must be in \\[0, 64\\]" run --threads -1 --out ${CMAKE_CURRENT_BINARY_DIR}/run_bad)
rotorsim_config_variant(film_threads_65 "[oil]" "[runup]\nfilm_threads = 65\n[oil]")
rotorsim_cli_test(run.config_film_threads_65 2 "film_threads_65.toml:108: runup.film_threads = 65: must be"
  run ${VARIANTS}/film_threads_65.toml --out ${CMAKE_CURRENT_BINARY_DIR}/run_bad)
rotorsim_model_variant_test(model.youngs_modulus_1e308 youngs_1e308 "youngs_modulus_GPa = 210.0" "youngs_modulus_GPa = 1e308"
  "youngs_1e308.toml:16: material.youngs_modulus_GPa = 1e\\+308: too large \\(not finite in SI units\\) \\[GPa\\]")
rotorsim_model_variant_test(model.supply_pressure_1e308 supply_1e308 "supply_pressure_bar = 2.0 " "supply_pressure_bar = 1e308"
  "supply_1e308.toml:84: bearings\\[0\\].supply_pressure_bar = 1e\\+308: too large")
# Damaged run files for the tests below (HDF5 C API, no rotorsim code).
add_executable(damage_run_file damage_run_file.cpp)
target_link_libraries(damage_run_file PRIVATE rotorsim_core)
add_test(NAME cli.run.resume_keeps_recorded_model_config_never_shortens_or_pads
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/resume_checks.sh ${ROTORSIM} $<TARGET_FILE:damage_run_file>
                 ${RUN_CONFIGS}/checkpoint_5ms.toml ${CMAKE_CURRENT_BINARY_DIR}/resume_checks)
set_tests_properties(cli.run.resume_keeps_recorded_model_config_never_shortens_or_pads PROPERTIES TIMEOUT 120)
add_test(NAME cli.run.disk_full_one_line_exit_1
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/disk_full_checks.sh ${ROTORSIM} ${CMAKE_CURRENT_BINARY_DIR}/disk_full)
set_tests_properties(cli.run.disk_full_one_line_exit_1 PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77)
# A run stopped between two field snapshots (fields every 25 ms, stopped at 40 ms): the
# dashboard's default instant is the last one with fields, not the end of the run.
set(BETWEEN ${CMAKE_CURRENT_BINARY_DIR}/between_snapshots)
add_test(NAME cli.render.dashboard_run_stopped_between_snapshots COMMAND sh -c
  "rm -rf ${BETWEEN} && ${ROTORSIM} run --duration 0.04 --out ${BETWEEN} --quiet && ${ROTORSIM} render --input ${BETWEEN} --figure dashboard --size 640x360 --out ${BETWEEN}/dashboard.png && test -s ${BETWEEN}/dashboard.png")
set_tests_properties(cli.render.dashboard_run_stopped_between_snapshots PROPERTIES TIMEOUT 120 FIXTURES_SETUP run_between_snapshots)
# Damaged run files: one line naming the file, exit code 2 (not an uncaught HDF5 or
# allocation error).
# rotorsim_damaged_test(NAME PATTERN DAMAGE COMMAND): a copy of that run's run.h5 damaged by
# `damage_run_file COPY DAMAGE`, then `rotorsim COMMAND` with RUNFILE standing for the copy.
function(rotorsim_damaged_test name pattern damage command)
  set(copy ${CMAKE_CURRENT_BINARY_DIR}/damaged_${name}.h5)
  string(REPLACE "RUNFILE" "${copy}" command "${command}")
  add_test(NAME cli.damaged.${name} COMMAND sh -c
    "cp ${BETWEEN}/run.h5 ${copy} && $<TARGET_FILE:damage_run_file> ${copy} ${damage} && sh ${EXPECT} 2 '${pattern}' -- ${ROTORSIM} ${command}")
  set_tests_properties(cli.damaged.${name} PROPERTIES FIXTURES_REQUIRED run_between_snapshots TIMEOUT 60)
endfunction()
rotorsim_damaged_test(missing_dataset "damaged_missing_dataset.h5: not a rotorsim run file \\(dataset .ring_speed_Hz. missing\\)"
  "delete /timeseries/ring_speed_Hz" "analyze RUNFILE --no-figures --out ${CMAKE_CURRENT_BINARY_DIR}/damaged_out")
rotorsim_damaged_test(huge_grid_attribute "damaged_huge_grid_attribute.h5: damaged run file \\(/fields/B1.inner N_phi = 1000000000"
  "set-int /fields/B1.inner N_phi 1000000000" "render --input RUNFILE --figure field --out ${CMAKE_CURRENT_BINARY_DIR}/damaged.png")
rotorsim_damaged_test(grid_attribute_mismatch "damaged_grid_attribute_mismatch.h5: damaged run file \\(/fields/B1.inner/p_Pa is 64x16, its N_phi x N_z attributes say 64x32\\)"
  "set-int /fields/B1.inner N_z 32" "render --input RUNFILE --figure field --out ${CMAKE_CURRENT_BINARY_DIR}/damaged.png")
rotorsim_damaged_test(missing_field "damaged_missing_field.h5: damaged run file \\(/fields/B1.inner/F missing\\)"
  "delete /fields/B1.inner/F" "render --input RUNFILE --figure field --out ${CMAKE_CURRENT_BINARY_DIR}/damaged.png")
# An output that is an input is refused before anything is written.
rotorsim_cli_test(render.out_is_the_input 2 "render: --out = .*between_snapshots/run.h5: is the input"
  render --input ${BETWEEN} --figure ring-speed --out ${BETWEEN}/run.h5)
set_tests_properties(cli.render.out_is_the_input PROPERTIES FIXTURES_REQUIRED run_between_snapshots)
add_test(NAME cli.compare.diff_is_an_input COMMAND sh -c
  "cp ${G}/field.png diff_a.png && cp ${G}/field-gauge.png diff_b.png && sh ${EXPECT} 2 'compare: --diff = diff_a.png: is the input diff_a.png' -- ${ROTORSIM} compare diff_a.png diff_b.png --diff diff_a.png && cmp diff_a.png ${G}/field.png")
# Sizes that cannot be allocated: refused (exit 2) or one line (exit 1), never exit 3.
rotorsim_cli_test(render.size_too_large 2 "render: 16384x16384 px: more than 32 Mpx" render --figure field --size 16384x16384 --out x.png)
rotorsim_cli_test(film.grid_too_large 2 "--grid = 4096x1024: must be NPHIxNZ with .*NPHI x NZ <= 262144 cells" film --grid 4096x1024)
add_test(NAME cli.run.folder_in_use_refused_stale_lock_ignored
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/folder_lock_checks.sh ${ROTORSIM} ${CMAKE_CURRENT_BINARY_DIR}/folder_lock)
set_tests_properties(cli.run.folder_in_use_refused_stale_lock_ignored PROPERTIES TIMEOUT 120)
add_test(NAME cli.run.short_runup_determinism_resume_ctrl_c
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_checks.sh ${ROTORSIM} ${RUN_CONFIGS}/checkpoint_5ms.toml ${CMAKE_CURRENT_BINARY_DIR}/run_checks)
set_tests_properties(cli.run.short_runup_determinism_resume_ctrl_c PROPERTIES TIMEOUT 300)
# Synthetic run-ups (tests/support/SyntheticRunFile.h) for analyze / render --input / the
# study report: the paper's Half-Sommerfeld and two-phase branch ranges (Table 5) planted.
add_executable(make_synthetic_run make_synthetic_run.cpp)
target_link_libraries(make_synthetic_run PRIVATE rotorsim_core)
target_include_directories(make_synthetic_run PRIVATE ${PROJECT_SOURCE_DIR})
set(SYN ${CMAKE_CURRENT_BINARY_DIR}/synthetic)
add_test(NAME cli.synthetic_runs COMMAND sh -c
  "$<TARGET_FILE:make_synthetic_run> ${SYN}/hs half-sommerfeld 658 1038 1329 2368 && $<TARGET_FILE:make_synthetic_run> ${SYN}/tp two-phase 670 1070 1303 2511")
set_tests_properties(cli.synthetic_runs PROPERTIES FIXTURES_SETUP synthetic_runs TIMEOUT 120)
function(rotorsim_synthetic_test name code pattern)
  rotorsim_cli_test(${name} ${code} "${pattern}" ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES FIXTURES_REQUIRED synthetic_runs)
endfunction()
rotorsim_synthetic_test(render.orbit_from_run 0 "wrote .*cli_orbit_run.png: orbit"
  render --figure orbit --input ${SYN}/hs --bearing B2 --time 2.0 --size 600x600 --dpi 100 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_orbit_run.png)
rotorsim_synthetic_test(render.eccentricity_from_run 0 "wrote .*cli_ecc_run.png: eccentricity"
  render --figure eccentricity --input ${SYN}/hs --size 800x500 --dpi 100 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_ecc_run.png)
rotorsim_synthetic_test(render.eccentricity_unknown_bearing 2 "--bearing = B5: not in .*bearings: B1, B2"
  render --figure eccentricity --input ${SYN}/hs --bearing B5 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_ecc_b5.png)
rotorsim_synthetic_test(render.dashboard_from_run 0 "wrote .*cli_dash_run.png: dashboard"
  render --figure dashboard --input ${SYN}/tp --time 3.9 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_dash_run.png)
rotorsim_synthetic_test(render.field_from_run 0 "wrote .*cli_field_run.png: field"
  render --figure field --input ${SYN}/tp/run.h5 --film B1.outer --time 3.9 --size 800x500 --dpi 100 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_field_run.png)
rotorsim_synthetic_test(render.time_after_run 2 "--time = 9.*outside"
  render --figure orbit --input ${SYN}/hs --time 9 --out ${CMAKE_CURRENT_BINARY_DIR}/x.png)
rotorsim_synthetic_test(render.unknown_bearing 2 "--bearing = B9: not in"
  render --figure orbit --input ${SYN}/hs --bearing B9 --out ${CMAKE_CURRENT_BINARY_DIR}/x.png)

# rotorsim analyze on the synthetic run-ups: the planted branches come back within one
# window (speed) and one bin (frequency), every film has its F_min, the figures exist.
add_executable(check_analysis_json check_analysis_json.cpp)
target_link_libraries(check_analysis_json PRIVATE nlohmann_json::nlohmann_json)
set(ANA ${CMAKE_CURRENT_BINARY_DIR}/analyze_hs)
rotorsim_synthetic_test(analyze.synthetic 0 "wrote .*analysis.json" analyze ${SYN}/hs --out ${ANA})
set_tests_properties(cli.analyze.synthetic PROPERTIES FIXTURES_SETUP analyzed_hs)
function(rotorsim_analyzed_test name)
  add_test(NAME cli.${name} COMMAND ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES FIXTURES_REQUIRED analyzed_hs TIMEOUT 60)
endfunction()
rotorsim_analyzed_test(analyze.first_whip $<TARGET_FILE:check_analysis_json> ${ANA}/analysis.json S2 0 658 1038 250)
rotorsim_analyzed_test(analyze.second_whip $<TARGET_FILE:check_analysis_json> ${ANA}/analysis.json S2 1 1329 2368)
rotorsim_analyzed_test(analyze.third_whip_bearing_plane $<TARGET_FILE:check_analysis_json> ${ANA}/analysis.json B1 2 2500 3000)
set(ANA_CHECK "cd ${ANA}")
foreach(f waterfall_S2 spectrogram_S2 full_spectrum_S2 full_spectrum_B1 waterfall_B1 spectrogram_B1 waterfall_B2 spectrogram_B2 eccentricity_B1 eccentricity_B2 ring_speed
          field_B1.inner field_B1.outer field_B2.inner field_B2.outer)
  string(APPEND ANA_CHECK " && test -s ${f}.png")
endforeach()
rotorsim_analyzed_test(analyze.figures sh -c "${ANA_CHECK}")
rotorsim_synthetic_test(analyze.no_figures 0 "wrote .*analyze_tp/analysis.json" analyze ${SYN}/tp/run.h5 --no-figures --out ${CMAKE_CURRENT_BINARY_DIR}/analyze_tp)
rotorsim_synthetic_test(analyze.bad_threshold 2 "--relative-threshold = 0.5: must be in \\[1, 1e6\\]" analyze ${SYN}/hs --relative-threshold 0.5)
# A 5 um absolute threshold is above the planted 3 and 4 um branches at S2: none found.
rotorsim_synthetic_test(analyze.threshold_decides 0 "S2  branches \\[Hz\\]: none" analyze ${SYN}/hs --no-figures --absolute-threshold 5 --out ${CMAKE_CURRENT_BINARY_DIR}/analyze_hs_5um)
rotorsim_cli_test(analyze.missing_run 2 "no such run file" analyze /nonexistent/run)
rotorsim_cli_test(analyze.no_dir 2 "DIR is required" analyze)
rotorsim_synthetic_test(analyze.unwritable_out 2 "--out = /proc/rotorsim: cannot create" analyze ${SYN}/hs --no-figures --out /proc/rotorsim)

# The study report (app/StudyReport.h, in rotorsim_app) on the two synthetic runs: Table 5
# with our columns.
add_executable(make_study_report make_study_report.cpp)
target_link_libraries(make_study_report PRIVATE rotorsim_app)
add_test(NAME cli.study_report.synthetic COMMAND sh ${EXPECT} 0 "wrote .*waterfall_compare_S2.png" --
  $<TARGET_FILE:make_study_report> ${SYN}/hs ${SYN}/tp ${CMAKE_CURRENT_BINARY_DIR}/study)
set_tests_properties(cli.study_report.synthetic PROPERTIES FIXTURES_REQUIRED synthetic_runs FIXTURES_SETUP study_report
  TIMEOUT 120)
add_test(NAME cli.study_report.table5_rows COMMAND sh -c
  "grep -E '^\\| 2nd oil whip \\[Hz\\] \\| 1383–2633 \\| 1329–2368 \\| 1303–2511 \\| 13[0-9][0-9]–23[0-9][0-9] \\| 1[23][0-9][0-9]–2[45][0-9][0-9] \\|' ${CMAKE_CURRENT_BINARY_DIR}/study/table5.md")
set_tests_properties(cli.study_report.table5_rows PROPERTIES FIXTURES_REQUIRED study_report)

# rotorsim run --video / render --video: ffprobe on the videos, back-pressure,
# the data files unchanged by the video, Ctrl-C.
find_program(FFPROBE_EXECUTABLE ffprobe REQUIRED)  # Debian's ffmpeg (setup.sh)
add_test(NAME cli.run.video_ffprobe_backpressure_ctrl_c
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/video_checks.sh ${ROTORSIM} ${FFPROBE_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/video_checks)
set_tests_properties(cli.run.video_ffprobe_backpressure_ctrl_c PROPERTIES TIMEOUT 300)
# The live and the recorded path draw the same dashboard frames (render/DashboardBuilder.h).
add_test(NAME cli.video.live_equals_recorded
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/live_recorded_frames.sh ${ROTORSIM} ${CMAKE_CURRENT_BINARY_DIR}/live_recorded)
set_tests_properties(cli.video.live_equals_recorded PROPERTIES TIMEOUT 300)
rotorsim_cli_test(run.video_odd_size 2 "--size 641x360: width and height must be even" run --duration 0.01 --out ${CMAKE_CURRENT_BINARY_DIR}/run_bad --video ${CMAKE_CURRENT_BINARY_DIR}/odd.mp4 --size 641x360)
rotorsim_cli_test(run.video_resume 2 "--resume with --video" run --resume ${CMAKE_CURRENT_BINARY_DIR}/run_checks/a --video ${CMAKE_CURRENT_BINARY_DIR}/x.mp4)
# The main job's form, short: both models 50 ms, the video inside the study's own, not yet
# existing, folder.
rotorsim_cli_test(study.short_with_video_inside_new_out 0 "the two-phase run-up video is .*study_new/runup.mp4" study --out ${CMAKE_CURRENT_BINARY_DIR}/study_new --video ${CMAKE_CURRENT_BINARY_DIR}/study_new/runup.mp4 --size 640x360 --duration 0.05)

# The lumped short-bearing case: automatic film threads, thread-count and --resume bit identity.
add_test(NAME cli.run.lumped_case_threads_and_resume_bit_identical
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/lumped_case_checks.sh ${ROTORSIM}
                 ${PROJECT_SOURCE_DIR}/assets/jeffcott_short_bearing.toml ${CMAKE_CURRENT_BINARY_DIR}/lumped_case)
set_tests_properties(cli.run.lumped_case_threads_and_resume_bit_identical PROPERTIES TIMEOUT 120)

# Determinism: 10 ms of the default run-up with --threads 1 and --threads 2, each
# timeseries.csv against one stored SHA-256. The hash holds for this build (Release,
# -ffp-contract=off) with Debian 12's compiler and libraries. After a change meant to change
# the numbers, regenerate it and state why in the commit:
#   build/bin/rotorsim run --duration 0.01 --threads 1 --quiet --out /tmp/h && sha256sum /tmp/h/timeseries.csv
set(ROTORSIM_RUNUP_10MS_SHA256 "6b18441a01797d641dd60cf0728439d4f3c7f7a8880cc953e9673784c7690388")
add_test(NAME cli.run.determinism_threads_1_2_stored_hash
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/determinism_hash.sh ${ROTORSIM} ${CMAKE_CURRENT_BINARY_DIR}/determinism
                 ${ROTORSIM_RUNUP_10MS_SHA256})
set_tests_properties(cli.run.determinism_threads_1_2_stored_hash PROPERTIES TIMEOUT 300)

# rotorsim sweep: parameter studies on one machine and under MPI.
set(SWEEPS ${CMAKE_CURRENT_SOURCE_DIR}/sweeps)
add_test(NAME cli.sweep.jobs_mpi_resume_failure
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/sweep_checks.sh ${ROTORSIM} ${SWEEPS} ${CMAKE_CURRENT_BINARY_DIR}/sweep_checks)
set_tests_properties(cli.sweep.jobs_mpi_resume_failure PROPERTIES TIMEOUT 900)
rotorsim_cli_test(sweep.help 0 "--jobs" sweep --help)
rotorsim_cli_test(sweep.no_file 2 "cannot read a sweep file" sweep /nonexistent/sweep.toml)
rotorsim_cli_test(sweep.unknown_key 2 "case 000.*inner_clearence_um.*unknown key" sweep ${SWEEPS}/bad_key.toml --out ${CMAKE_CURRENT_BINARY_DIR}/sweep_bad)
rotorsim_cli_test(sweep.bad_index 2 "bearings\\[7\\].*has 2 elements" sweep ${SWEEPS}/bad_index.toml --out ${CMAKE_CURRENT_BINARY_DIR}/sweep_bad)
rotorsim_cli_test(sweep.empty_values 2 "'values' must be a non-empty array" sweep ${SWEEPS}/empty_values.toml --out ${CMAKE_CURRENT_BINARY_DIR}/sweep_bad)
rotorsim_cli_test(sweep.out_of_range 2 "case 001.*inner_clearance_um = -1: must be > 0" sweep ${SWEEPS}/out_of_range.toml --out ${CMAKE_CURRENT_BINARY_DIR}/sweep_bad)
rotorsim_cli_test(sweep.path_typo 2 "bearing\\[\\*\\].*no array of tables \\[\\[bearing\\]\\]" sweep ${SWEEPS}/bad_path.toml --out ${CMAKE_CURRENT_BINARY_DIR}/sweep_bad)
rotorsim_cli_test(sweep.bad_count 2 "'count' must be an integer in \\[1, 10000\\]" sweep ${SWEEPS}/bad_count.toml --out ${CMAKE_CURRENT_BINARY_DIR}/sweep_bad)
rotorsim_cli_test(sweep.missing_temperature_table 2 "case 000.*runup.temperature_table.*no_such_table.csv: cannot open" sweep ${SWEEPS}/table_missing.toml --out ${CMAKE_CURRENT_BINARY_DIR}/sweep_bad)
# A table path relative to the sweep file still reaches the cases (written two folders down).
add_test(NAME cli.sweep.temperature_table_relative_to_the_sweep_file COMMAND sh -c
         "rm -rf \"$1\" && sh ${EXPECT} 0 '1 cases: 1 done, 0 failed' -- ${ROTORSIM} sweep ${SWEEPS}/table_relative.toml --out \"$1\" --jobs 1"
         sh ${CMAKE_CURRENT_BINARY_DIR}/sweep_table_relative)
set_tests_properties(cli.sweep.temperature_table_relative_to_the_sweep_file PROPERTIES TIMEOUT 120)
# rotorsim converge: bad input, and the known-order case. The paper rotor on linear supports
# at constant speed (configs/linear_supports_700Hz.toml) has a closed-form steady orbit; the
# time refinement of its window must show ROS2's order 2 and a GCI that brackets the error.
rotorsim_cli_test(converge.help 0 "--window" converge --help)
rotorsim_cli_test(converge.window_outside 2 "--window = 9:10: must lie within the run-up, \\[0, 5\\] s"
  converge --window 9:10 --out ${CMAKE_CURRENT_BINARY_DIR}/converge_bad)
rotorsim_cli_test(converge.window_reversed 2 "--window = 0.2:0.1: must be T0:T1 in seconds with T1 > T0"
  converge --window 0.2:0.1 --out ${CMAKE_CURRENT_BINARY_DIR}/converge_bad)
rotorsim_cli_test(converge.window_garbage 2 "--window = 0.1-0.2: must be T0:T1"
  converge --window 0.1-0.2 --out ${CMAKE_CURRENT_BINARY_DIR}/converge_bad)
rotorsim_cli_test(converge.levels_one 2 "--levels = 1: must be in \\[2, 5\\]"
  converge --window 0.1:0.2 --levels 1 --out ${CMAKE_CURRENT_BINARY_DIR}/converge_bad)
rotorsim_cli_test(converge.levels_six 2 "--levels = 6: must be in \\[2, 5\\]"
  converge --window 0.1:0.2 --levels 6 --out ${CMAKE_CURRENT_BINARY_DIR}/converge_bad)
rotorsim_cli_test(converge.unknown_refine 2 "--refine = space: must be one of grid, grid-circumferential, grid-axial, time, both"
  converge --window 0.1:0.2 --refine space --out ${CMAKE_CURRENT_BINARY_DIR}/converge_bad)
rotorsim_cli_test(converge.no_window 2 "--window is required" converge)
add_executable(check_converge_json check_converge_json.cpp)
target_link_libraries(check_converge_json PRIVATE rotorsim_core)
target_include_directories(check_converge_json PRIVATE ${PROJECT_SOURCE_DIR})
set(CONV ${CMAKE_CURRENT_BINARY_DIR}/converge_linear)
add_test(NAME cli.converge.linear_supports_known_order COMMAND sh -c
  "${ROTORSIM} converge ${RUN_CONFIGS}/linear_supports_700Hz.toml --window 0.04:0.05 --levels 3 --refine time --quiet --out ${CONV} && test -s ${CONV}/converge.png && $<TARGET_FILE:check_converge_json> ${CONV}/converge.json ${RUN_CONFIGS}/linear_supports_700Hz.toml")
set_tests_properties(cli.converge.linear_supports_known_order PROPERTIES TIMEOUT 900)
add_test(NAME cli.converge.from_a_recorded_run
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/converge_from_checks.sh ${ROTORSIM}
                 ${PROJECT_SOURCE_DIR}/assets/jeffcott_short_bearing.toml ${CMAKE_CURRENT_BINARY_DIR}/converge_from)
set_tests_properties(cli.converge.from_a_recorded_run PROPERTIES TIMEOUT 300)

# rotorsim live: bad options are one-line errors before the server starts (the session itself
# is tested in a browser: tests/live/browser_test.py).
rotorsim_cli_test(live.help 0 "--replay" live --help)
rotorsim_cli_test(live.bad_size 2 "live: --size = 4000x100: must be WxH, even, from 320x200 to 1920x1080" live --size 4000x100)
rotorsim_cli_test(live.bad_bind 2 "live: --bind = nowhere: not an IP address" live --bind nowhere)
rotorsim_cli_test(live.bad_port 2 "live: --port = 70000: must be in \\[0, 65535\\]" live --port 70000)
rotorsim_cli_test(live.no_replay 2 "live: --replay /nonexistent: no run.h5 in this folder" live --replay /nonexistent)
rotorsim_cli_test(live.bad_model 2 "live: --model = gumbel: must be one of" live --model gumbel)
rotorsim_cli_test(live.unwritable_out 2 "live: --out = /proc/rotorsim: cannot create" live --port 0 --out /proc/rotorsim)
