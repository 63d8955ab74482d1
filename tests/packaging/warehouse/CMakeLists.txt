# A user's project: a warehouse domain of its own, with its planning tool and its
# benchmark from the library (hybrid::tools), built against the installed package.
# The domain's planners compile once, in warehouse_planners, for both tools.
cmake_minimum_required(VERSION 3.20)
project(warehouse LANGUAGES CXX)

find_package(hybrid CONFIG REQUIRED COMPONENTS tools)

add_library(warehouse_planners STATIC planners.cpp)
target_link_libraries(warehouse_planners PUBLIC hybrid::hybrid)
foreach(tool plan bench bfs)
  add_executable(warehouse-${tool} ${tool}.cpp)
  target_link_libraries(warehouse-${tool} PRIVATE hybrid::tools)
endforeach()
target_link_libraries(warehouse-plan PRIVATE warehouse_planners)
target_link_libraries(warehouse-bench PRIVATE warehouse_planners)
foreach(target warehouse_planners warehouse-plan warehouse-bench warehouse-bfs)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror)
endforeach()
