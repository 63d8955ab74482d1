# A user's project: a warehouse domain of its own, with its planning tool and its
# benchmark from the library (hybrid::tools), built against the installed package.
cmake_minimum_required(VERSION 3.20)
project(warehouse LANGUAGES CXX)

find_package(hybrid CONFIG REQUIRED COMPONENTS tools)

foreach(tool plan bench bfs)
  add_executable(warehouse-${tool} ${tool}.cpp)
  target_link_libraries(warehouse-${tool} PRIVATE hybrid::tools)
  target_compile_options(warehouse-${tool} PRIVATE -Wall -Wextra -Werror)
endforeach()
