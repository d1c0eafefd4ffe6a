# Fuzz targets for every reader of outside input (docs/RELIABILITY.md "Fuzzing"), each a libFuzzer
# entry point LLVMFuzzerTestOneInput with its seed corpus in corpus/<target>/:
#   fuzz_scenario  scenario INI text (+ --set overrides, [render] and [vslam] sections)
#   fuzz_tum       a TUM RGB-D folder (lists, ground truth, camera INI, PNG/JPEG images) as an archive
#   fuzz_rawlog    MRPT rawlog bytes, through the reader and the tracker's frame conversion
#   fuzz_atlas     atlas.bin bytes (vslam::Atlas::load, then the loaded atlas's accessors and save)
#   fuzz_grid      a map folder's grid.yaml + grid.pgm and grid.gridmap as an archive (mapping's loaders)
# With -DLIGHTNAV_FUZZ=ON (clang; scripts/fuzz.sh) they link libFuzzer's driver. In ordinary builds
# they get a replay main (replay_main.cpp) and ctest runs each over its committed corpus, so the
# release and sanitizer test builds check that no seed regresses.
if(NOT TARGET lightnav_vslam OR NOT TARGET lightnav_render)
  return()  # the readers' modules are not in this build
endif()

# lightnav_add_fuzz_target(NAME SOURCES src... DEPS targets...): corpus in corpus/<NAME without "fuzz_">/.
function(lightnav_add_fuzz_target NAME)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  if(LIGHTNAV_FUZZ)
    add_executable(${NAME} ${ARG_SOURCES})
    target_link_options(${NAME} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${NAME} ${ARG_SOURCES} replay_main.cpp)
    string(REPLACE "fuzz_" "" corpus ${NAME})
    add_test(NAME ${NAME}_corpus COMMAND ${NAME} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${corpus})
    set_tests_properties(${NAME}_corpus PROPERTIES TIMEOUT 300)
  endif()
  target_link_libraries(${NAME} PRIVATE ${ARG_DEPS})
endfunction()

lightnav_add_fuzz_target(fuzz_scenario SOURCES fuzz_scenario.cpp DEPS lightnav::world lightnav::render lightnav::vslam)
lightnav_add_fuzz_target(fuzz_tum SOURCES fuzz_tum.cpp DEPS lightnav::vslam)
lightnav_add_fuzz_target(fuzz_atlas SOURCES fuzz_atlas.cpp DEPS lightnav::vslam z)
if(TARGET lightnav_mapping)
  lightnav_add_fuzz_target(fuzz_grid SOURCES fuzz_grid.cpp DEPS lightnav::mapping)
endif()
# allocation_cap.cpp: a memory budget (256 MiB per allocation, 1 GiB (small ones: + 16 MiB) or 262,144 blocks live
# per input) and a throwing mrpt::aligned_malloc (see the file).
# jpeg_error_handler.cpp: libjpeg's error_exit throws instead of calling exit() (see the file).
lightnav_add_fuzz_target(fuzz_rawlog SOURCES fuzz_rawlog.cpp allocation_cap.cpp jpeg_error_handler.cpp
  DEPS lightnav::vslam ${CMAKE_DL_LIBS})
