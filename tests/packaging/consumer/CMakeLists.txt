# A user's project consuming hybrid, as the packaging tests build it:
#   -DHYBRID_CONSUMER_MODE=find_package      (with CMAKE_PREFIX_PATH at an install)
#   -DHYBRID_CONSUMER_MODE=add_subdirectory  (with HYBRID_SOURCE_DIR at the source tree)
cmake_minimum_required(VERSION 3.20)
project(hybrid_consumer LANGUAGES CXX)

if(HYBRID_CONSUMER_MODE STREQUAL "find_package")
  find_package(hybrid CONFIG REQUIRED)
  message(STATUS "hybrid ${hybrid_VERSION} from ${hybrid_DIR}")
elseif(HYBRID_CONSUMER_MODE STREQUAL "add_subdirectory")
  add_subdirectory(${HYBRID_SOURCE_DIR} hybrid)
  get_directory_property(hybrid_VERSION DIRECTORY ${HYBRID_SOURCE_DIR} DEFINITION hybrid_VERSION)
  # As a subproject, hybrid adds its library target and nothing else.
  foreach(target hybrid_dev hybrid_catch_main)
    if(TARGET ${target})
      message(FATAL_ERROR "add_subdirectory(hybrid) added its own target ${target}")
    endif()
  endforeach()
else()
  message(FATAL_ERROR "HYBRID_CONSUMER_MODE must be find_package or add_subdirectory")
endif()

add_executable(hybrid_consumer main.cpp)
target_link_libraries(hybrid_consumer PRIVATE hybrid::hybrid)
target_compile_options(hybrid_consumer PRIVATE -Wall -Wextra -Werror)
# hybrid/version.hpp must say the version CMake knows the package by.
target_compile_definitions(hybrid_consumer PRIVATE EXPECTED_HYBRID_VERSION="${hybrid_VERSION}")

# A domain of the user's own, built with warnings as errors (the library's headers
# must stay quiet about their own code). Only as a subproject: the include folders of
# an installed (imported) target are system folders, whose warnings GCC does not report.
if(HYBRID_CONSUMER_MODE STREQUAL "add_subdirectory")
  add_executable(hybrid_consumer_warnings warnings.cpp)
  target_link_libraries(hybrid_consumer_warnings PRIVATE hybrid::hybrid)
  target_compile_options(hybrid_consumer_warnings PRIVATE -Wall -Wextra -Werror)
endif()
