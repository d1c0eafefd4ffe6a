# A project of its own that uses an installed lightnav (cmake --install <build> --prefix <P>):
#   cmake -S docs/examples/find_package_planning -B /tmp/ex -DCMAKE_PREFIX_PATH=<P>
#   cmake --build /tmp/ex && /tmp/ex/plan_paper_room scenarios/paper_room.ini
cmake_minimum_required(VERSION 3.16)
project(find_package_planning VERSION 1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(lightnav 0.1 REQUIRED COMPONENTS world planning)

add_executable(plan_paper_room main.cpp)
target_compile_options(plan_paper_room PRIVATE -Wall -Wextra)
target_link_libraries(plan_paper_room PRIVATE lightnav::world lightnav::planning)
