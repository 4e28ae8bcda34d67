# Tests through the trestle-cli binary as a user runs it: exit codes and messages.
#
# trestle_cli_test(NAME ARGS a b ... [EXIT code] [EXPECT regex ...] [REJECT regex ...]
#                  [FIXTURES_SETUP name] [FIXTURES_REQUIRED name])
# runs `trestle-cli a b ...` in a scratch folder (${CLI_WORK}) and checks that it exits with
# `code` (0 by default), that its output (stdout and stderr) matches every EXPECT and none of the
# REJECT regular expressions. A test that writes a file others read names it FIXTURES_SETUP.
set(CLI_WORK ${CMAKE_CURRENT_BINARY_DIR}/work)
set(CLI_DATA ${PROJECT_SOURCE_DIR}/tests/data)

function(trestle_cli_test name)
  cmake_parse_arguments(T "" "EXIT;FIXTURES_SETUP;FIXTURES_REQUIRED" "ARGS;EXPECT;REJECT" ${ARGN})
  if(NOT DEFINED T_EXIT)
    set(T_EXIT 0)
  endif()
  set(spec "${CMAKE_CURRENT_BINARY_DIR}/spec/${name}.cmake")
  set(text "set(EXIT ${T_EXIT})\nset(WORKDIR [==[${CLI_WORK}]==])\n")
  foreach(list ARGS EXPECT REJECT)
    string(APPEND text "set(${list}")
    foreach(item IN LISTS T_${list})
      string(APPEND text " [==[${item}]==]")
    endforeach()
    string(APPEND text ")\n")
  endforeach()
  file(WRITE "${spec}" "${text}")
  add_test(NAME cli.${name}
    COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:trestle-cli> -DSPEC=${spec}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/RunCli.cmake)
  set_tests_properties(cli.${name} PROPERTIES LABELS cli TIMEOUT 60)
  if(T_FIXTURES_SETUP)
    set_tests_properties(cli.${name} PROPERTIES FIXTURES_SETUP ${T_FIXTURES_SETUP})
  endif()
  if(T_FIXTURES_REQUIRED)
    set_tests_properties(cli.${name} PROPERTIES FIXTURES_REQUIRED ${T_FIXTURES_REQUIRED})
  endif()
endfunction()

# --- LAZ ---------------------------------------------------------------------------------------
trestle_cli_test(info_laz ARGS info ${CLI_DATA}/laz/format6.laz
  EXPECT "format: +LAZ" "las.point_format=6" "points: +3000" "scanner_channel")
trestle_cli_test(convert_las_to_laz ARGS convert -q ${CLI_DATA}/laz/format3.las format3-copy.laz
  FIXTURES_SETUP laz_written)
trestle_cli_test(info_written_laz ARGS info format3-copy.laz
  EXPECT "format: +LAZ" "points: +3000" "range_cm" FIXTURES_REQUIRED laz_written)
trestle_cli_test(convert_laz_to_ply ARGS convert ${CLI_DATA}/laz/format8.laz format8.ply
  EXPECT "wrote 3000 points")
trestle_cli_test(info_truncated_laz ARGS info ${CLI_DATA}/laz/damaged/truncated.laz
  EXIT 1 EXPECT "truncated.laz" "chunk table" REJECT "points:")
trestle_cli_test(info_laszip_version1 ARGS info ${CLI_DATA}/laz/damaged/point10-version1.laz
  EXIT 1 EXPECT "point10 v1" "LASzip 1.x" "version 3.4.3" REJECT "points:")
trestle_cli_test(convert_missing_laz ARGS convert no-such-file.laz out.las
  EXIT 1 EXPECT "no-such-file.laz")

# --- simulate and dataset sensors ----------------------------------------------------------------
trestle_cli_test(simulate_unknown_sensor ARGS simulate seed:1 --sensor velodyne --out never.ply
  EXIT 1 EXPECT "unknown sensor 'velodyne'" "livox-oblique" REJECT "points in")
trestle_cli_test(simulate_als ARGS simulate seed:2 --sensor als --density 8 --out als.ply -q
  FIXTURES_SETUP als_cloud)
trestle_cli_test(simulate_als_density_out_of_range ARGS simulate seed:2 --sensor als --density 900 --out never.ply
  EXIT 1 EXPECT "0.5 to 200")
trestle_cli_test(dataset_sensor_and_mix ARGS dataset --count 1 --sensor tls --mix default --out never
  EXIT 1 EXPECT "give one of the two")
trestle_cli_test(dataset_als_with_preview ARGS dataset --count 2 --seed 7 --sensor als --out ds-als --preview ds-als/preview -q
  EXPECT "contact sheet: ds-als/preview/index.html")
trestle_cli_test(dataset_unknown_sensor ARGS dataset --count 1 --sensor velodyne --out never
  EXIT 1 EXPECT "unknown sensor 'velodyne'")
trestle_cli_test(dataset_unknown_family ARGS dataset --count 1 --family truss --out never
  EXIT 1 EXPECT "unknown bridge family 'truss'" "steel-plate-girder")

# --- scene: the varied families ------------------------------------------------------------------
trestle_cli_test(scene_deck_arch ARGS scene --seed 3 --family deck-arch --out arch.ply
  EXPECT "deck arch under [0-9]+ deck girders" "arch rise" "crossing valley" "wrote [0-9]+ faces")
trestle_cli_test(scene_mix_curved ARGS scene --seed 13 --mix default --out curved.ply
  EXPECT "curve radius -181.06")
trestle_cli_test(scene_unknown_family ARGS scene --seed 3 --family truss --out never.ply
  EXIT 1 EXPECT "unknown bridge family 'truss'" "through-truss" REJECT "wrote")
trestle_cli_test(dataset_mix_tally ARGS dataset --count 3 --seed 1000 --mix default --mode sampling --density 2 --out ds-mix
  EXPECT "family: T girder 1; deck arch 1; steel plate girder 1" "crossing: river 1; road 1; valley 1"
    "parapet: mesh fence 1; noise wall 1; pedestrian railing on a sidewalk 1" "class shares by sensor"
    "sampling +[0-9.]+")

# --- eval against other truths, thinning -----------------------------------------------------------
# The simulated cloud's own classes read as agency codes: 1-3 are the bridge, 0 background; the
# same cloud as the prediction must then score a perfect bridge.
trestle_cli_test(eval_bridge_codes ARGS eval --truth als.ply --pred als.ply --bridge-codes 1,2,3
  --background-codes 0 -q
  EXPECT "bridge +100.000" "background +100.000" FIXTURES_REQUIRED als_cloud)
trestle_cli_test(eval_truth_class ARGS eval --truth als.ply --pred als.ply --truth-class parapet -q
  EXPECT "parapet +[0-9]\\.[0-9]+ " REJECT "parapet +100" FIXTURES_REQUIRED als_cloud)
trestle_cli_test(eval_bad_codes ARGS eval --truth als.ply --pred als.ply --bridge-codes 17,x
  --background-codes 2 EXIT 1 EXPECT "'x' is not a class code")
trestle_cli_test(eval_codes_alone ARGS eval --truth als.ply --pred als.ply --bridge-codes 17
  EXIT 1 EXPECT "go together")
trestle_cli_test(convert_thin ARGS convert --thin 2 als.ply als-thin.ply
  EXPECT "thinned [0-9]+ points to [0-9]+ \\(one per 2 m cell\\)" FIXTURES_REQUIRED als_cloud)
# Longitude / latitude in degrees: refused before any feature is computed.
trestle_cli_test(partition_degrees ARGS partition ${CLI_DATA}/lonlat-degrees.xyz --out never.tpart
  EXIT 1 EXPECT "look like degrees" "reproject" REJECT "superpoints")

# --- the two binaries ------------------------------------------------------------------------------
# trestle-cli lists every command and hands the model, simulator and batch ones to
# trestle-cli-jobs; without that binary beside it (or in ../libexec/trestle) it says so.
trestle_cli_test(help_lists_every_command ARGS --help
  EXPECT "info " "partition " "eval " "scene " "train " "infer " "batch ")
trestle_cli_test(handed_over_help ARGS infer --help EXPECT "Usage: trestle-cli infer" "--model")
set(_alone ${CMAKE_CURRENT_BINARY_DIR}/alone)
add_test(NAME cli.jobs_binary_missing
  COMMAND ${CMAKE_COMMAND} -E env bash -c
    "rm -rf '${_alone}' && mkdir -p '${_alone}' && cp '$<TARGET_FILE:trestle-cli>' '${_alone}/' && '${_alone}/trestle-cli' infer x.ply; test $? -eq 127 && '${_alone}/trestle-cli' --version")
set_tests_properties(cli.jobs_binary_missing PROPERTIES LABELS cli TIMEOUT 60
  PASS_REGULAR_EXPRESSION "trestle-cli-jobs, which is not installed.*trestle-cli [0-9]")

# --- export ------------------------------------------------------------------------------------------
trestle_cli_test(export_las_codes ARGS export als.ply --format las --out als-codes.las -q
  FIXTURES_REQUIRED als_cloud FIXTURES_SETUP las_codes)
# The LAS holds only schema codes (17 the deck), so it reads back as class ids.
trestle_cli_test(info_exported_las ARGS info als-codes.las
  EXPECT "classification" "superstructure" FIXTURES_REQUIRED las_codes)
trestle_cli_test(export_label_list ARGS export als.ply --format labels --out als.labels
  EXPECT "wrote the labels of [0-9]+ points" FIXTURES_REQUIRED als_cloud)
trestle_cli_test(export_unlabelled ARGS export ${CLI_DATA}/lonlat-degrees.xyz --format spt-ply --out never.ply
  EXIT 1 EXPECT "has no class column")
trestle_cli_test(export_bad_format ARGS export als.ply --format shapefile --out never.shp
  EXIT 105 EXPECT "not in" "cloudcompare-ply" FIXTURES_REQUIRED als_cloud)
