include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# lightnav_add_module(NAME SOURCES src... PUBLIC_DEPS targets... PRIVATE_DEPS targets...)
# Declares library lightnav_<NAME> with alias lightnav::<NAME>; public headers live in
# modules/<NAME>/include/lightnav/<NAME>/ and are included as <lightnav/<NAME>/x.h>.
# Every module is installed (headers, library) and exported as lightnav::<NAME> in the
# lightnav CMake package (see lightnav_install_package below).
function(lightnav_add_module NAME)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(lightnav_${NAME} ${ARG_SOURCES})
  add_library(lightnav::${NAME} ALIAS lightnav_${NAME})
  target_include_directories(lightnav_${NAME} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:include>)
  target_link_libraries(lightnav_${NAME} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  # Installed shared modules (-DBUILD_SHARED_LIBS=ON) find each other next to themselves.
  set_target_properties(lightnav_${NAME} PROPERTIES EXPORT_NAME ${NAME} INSTALL_RPATH "$ORIGIN")
  install(TARGETS lightnav_${NAME} EXPORT lightnavTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/lightnav
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
  set_property(GLOBAL APPEND PROPERTY LIGHTNAV_MODULES ${NAME})
endfunction()

# --- the installed CMake package (find_package(lightnav)) -----------------------------------------
# lightnavConfig.cmake must find every package the exported targets name. With static libraries
# (the default) that is every dependency, private ones too (they are exported as $<LINK_ONLY:...>),
# so the list is gathered from the modules' link libraries once all modules are declared (a deferred
# call at the end of the top-level directory), and each imported target is mapped to the
# find_dependency() call that defines it. A module with a new kind of dependency fails here, at
# configure time, until a mapping is added to _lightnav_dependency_of.

# Sets ${OUT} to the config-file line that defines imported target DEP, "" for lightnav's own
# targets and for plain linker flags/libraries; appends OpenCV components to ${COMPONENTS}.
function(_lightnav_dependency_of DEP OUT COMPONENTS)
  set(line "")
  set(comps ${${COMPONENTS}})
  if(DEP MATCHES "^lightnav(::|_)" OR NOT DEP MATCHES "::|^opencv_")
    # one of ours, or a plain library / flag (-lm, Threads' -pthread): nothing to find
  elseif(DEP MATCHES "^mrpt::(.+)$")
    set(line "find_dependency(mrpt-${CMAKE_MATCH_1})")
  elseif(DEP MATCHES "^opencv_(.+)$")
    list(APPEND comps ${CMAKE_MATCH_1})
  elseif(DEP STREQUAL "Eigen3::Eigen")
    set(line "find_dependency(Eigen3 3.3 NO_MODULE)")
  elseif(DEP STREQUAL "box2d::box2d")
    set(line "find_dependency(box2d)")
  elseif(DEP STREQUAL "ZLIB::ZLIB")
    set(line "find_dependency(ZLIB)")
  elseif(DEP STREQUAL "Threads::Threads")
    set(line "find_dependency(Threads)")
  elseif(DEP MATCHES "^PkgConfig::(.+)$")
    # pkg_check_modules(<PREFIX> IMPORTED_TARGET <module>): the same call as the top level made
    string(TOLOWER "${CMAKE_MATCH_1}" module)
    set(p ${CMAKE_MATCH_1})
    set(line "find_dependency(PkgConfig)\nif(NOT TARGET ${DEP})\n  pkg_check_modules(${p} QUIET IMPORTED_TARGET ${module})\n  if(NOT ${p}_FOUND)\n    set(lightnav_NOT_FOUND_MESSAGE \"lightnav needs pkg-config module ${module}\")\n    set(lightnav_FOUND FALSE)\n    return()\n  endif()\nendif()")
  else()
    message(FATAL_ERROR "lightnav package: no find_dependency() known for '${DEP}' "
      "(add it to _lightnav_dependency_of in cmake/LightnavModule.cmake)")
  endif()
  set(${OUT} "${line}" PARENT_SCOPE)
  set(${COMPONENTS} "${comps}" PARENT_SCOPE)
endfunction()

# Writes and installs lightnavConfig.cmake, lightnavConfigVersion.cmake and lightnavTargets.cmake
# into <prefix>/lib/cmake/lightnav. Runs once, at the end of the top-level CMakeLists.txt.
function(lightnav_install_package)
  get_property(modules GLOBAL PROPERTY LIGHTNAV_MODULES)
  set(lines "")
  set(opencv_components "")
  foreach(m IN LISTS modules)
    get_target_property(direct lightnav_${m} LINK_LIBRARIES)
    get_target_property(iface lightnav_${m} INTERFACE_LINK_LIBRARIES)
    foreach(dep IN LISTS direct iface)
      if(dep MATCHES "^\\$<LINK_ONLY:(.+)>$")
        set(dep "${CMAKE_MATCH_1}")
      endif()
      if(NOT dep OR dep MATCHES "NOTFOUND$")
        continue()
      endif()
      _lightnav_dependency_of("${dep}" line opencv_components)
      if(line)
        list(APPEND lines "${line}")
      endif()
    endforeach()
  endforeach()
  list(REMOVE_DUPLICATES lines)
  if(opencv_components)
    list(REMOVE_DUPLICATES opencv_components)
    list(SORT opencv_components)
    list(JOIN opencv_components " " comps)
    list(APPEND lines "find_dependency(OpenCV 4 COMPONENTS ${comps})")
  endif()
  list(JOIN lines "\n" LIGHTNAV_FIND_DEPENDENCIES)
  set(LIGHTNAV_MODULES "${modules}")

  set(dest ${CMAKE_INSTALL_LIBDIR}/cmake/lightnav)
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/lightnavConfig.cmake.in
    ${PROJECT_BINARY_DIR}/lightnavConfig.cmake INSTALL_DESTINATION ${dest})
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/lightnavConfigVersion.cmake
    VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
  install(EXPORT lightnavTargets NAMESPACE lightnav:: FILE lightnavTargets.cmake DESTINATION ${dest})
  install(FILES ${PROJECT_BINARY_DIR}/lightnavConfig.cmake ${PROJECT_BINARY_DIR}/lightnavConfigVersion.cmake
    DESTINATION ${dest})
endfunction()
# Included from the top-level CMakeLists.txt before the modules: run once all of them are declared
# (at the end of that directory; modules may add link libraries after lightnav_add_module).
if(CMAKE_VERSION VERSION_LESS 3.19)
  message(FATAL_ERROR "lightnav needs CMake 3.19 or newer (cmake_language(DEFER)); Debian 12 has 3.25")
endif()
cmake_language(DEFER CALL lightnav_install_package)

# Writes <build>/module_graph.txt, one line per module: "name: its direct lightnav dependencies"
# (public and private, sorted), as the targets declare them. tests/architecture checks it against
# docs/architecture.md and against what each module's sources include.
function(lightnav_write_module_graph)
  get_property(modules GLOBAL PROPERTY LIGHTNAV_MODULES)
  set(text "")
  foreach(m IN LISTS modules)
    get_target_property(direct lightnav_${m} LINK_LIBRARIES)
    set(deps "")
    foreach(dep IN LISTS direct)
      if(dep MATCHES "^lightnav(::|_)(.+)$")
        set(d "${CMAKE_MATCH_2}")
        if(d STREQUAL "ipopt_ldl")  # the ldl module's Ipopt plug-in library
          set(d ldl)
        endif()
        list(APPEND deps ${d})
      endif()
    endforeach()
    list(REMOVE_DUPLICATES deps)
    list(SORT deps)
    list(JOIN deps " " joined)
    string(APPEND text "${m}: ${joined}\n")
  endforeach()
  file(WRITE ${PROJECT_BINARY_DIR}/module_graph.txt "${text}")
endfunction()
cmake_language(DEFER CALL lightnav_write_module_graph)

# lightnav_add_test(NAME [ONE_PROCESS] SOURCES src... DEPS targets...): a gtest executable registered
# with CTest, one CTest test per gtest test. ONE_PROCESS registers the executable as one CTest test
# instead: for suites whose tests share one expensive fixture (a mapping drive), which would otherwise
# be rebuilt in every test's process. Tests may use the modules' public headers only.
function(lightnav_add_test NAME)
  cmake_parse_arguments(ARG "ONE_PROCESS" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${NAME} ${ARG_SOURCES})
  target_link_libraries(${NAME} PRIVATE ${ARG_DEPS} GTest::gtest_main)
  target_include_directories(${NAME} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)  # shared test helpers
  target_compile_definitions(${NAME} PRIVATE
    LIGHTNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    LIGHTNAV_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
  if(ARG_ONE_PROCESS)
    add_test(NAME ${NAME} COMMAND ${NAME})
    set_tests_properties(${NAME} PROPERTIES TIMEOUT 1800)
  else()
    include(GoogleTest)
    gtest_discover_tests(${NAME} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
  endif()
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
