# lightnav_add_module(NAME SOURCES src... PUBLIC_DEPS targets... PRIVATE_DEPS targets...)
# Declares library lightnav_<NAME> with alias lightnav::<NAME>; public headers live in
# modules/<NAME>/include/lightnav/<NAME>/ and are included as <lightnav/<NAME>/x.h>.
function(lightnav_add_module NAME)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(lightnav_${NAME} ${ARG_SOURCES})
  add_library(lightnav::${NAME} ALIAS lightnav_${NAME})
  target_include_directories(lightnav_${NAME} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:include>)
  target_link_libraries(lightnav_${NAME} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  set_target_properties(lightnav_${NAME} PROPERTIES EXPORT_NAME ${NAME})
endfunction()

# lightnav_add_test(NAME SOURCES src... DEPS targets...): a gtest executable registered with CTest.
# Tests may use the modules' public headers only.
function(lightnav_add_test NAME)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${NAME} ${ARG_SOURCES})
  target_link_libraries(${NAME} PRIVATE ${ARG_DEPS} GTest::gtest_main)
  target_compile_definitions(${NAME} PRIVATE
    LIGHTNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    LIGHTNAV_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
  include(GoogleTest)
  gtest_discover_tests(${NAME} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endfunction()

# lightnav_add_bench(NAME SOURCES src... DEPS targets...): a Google Benchmark program.
function(lightnav_add_bench NAME)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${NAME} ${ARG_SOURCES})
  target_link_libraries(${NAME} PRIVATE ${ARG_DEPS} benchmark::benchmark_main)
  target_compile_definitions(${NAME} PRIVATE
    LIGHTNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    LIGHTNAV_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
endfunction()
