# fxr as a CMake package: the core (core/src/*.c) as the static library
# target fxr::fxr.  The Makefile stays the repo's own entry point (make,
# make test); this file is for projects that take fxr in:
#
#   add_subdirectory(path/to/fxr)            # or FetchContent
#   target_link_libraries(app PRIVATE fxr::fxr)
#
# or, after `cmake --install`, find_package(fxr REQUIRED) and the same
# target_link_libraries line.  Options (cache variables):
#   FXR_CONFIG_FILE   a configuration header (e.g. one fxr-bake wrote); the
#                     core is built with -DFXR_CONFIG_FILE="<its name>" and
#                     every target linking fxr::fxr gets the same definition
#                     and include directory, so the core and its users always
#                     agree on the options.  Empty: every option's default.
#   FXR_FREESTANDING  ON (default): -ffreestanding, and GCC's
#                     -fno-tree-loop-distribute-patterns so no loop becomes a
#                     memset/memcpy call (the core links with -nostdlib).
#   FXR_WARNINGS      ON (default): -Wall -Wextra -pedantic on the core.
#   FXR_WERROR        OFF (default): warnings are errors.
#   FXR_INSTALL       install rules (default: ON when this is the top project).
# Cross builds: pass a toolchain file, e.g.
#   cmake -DCMAKE_TOOLCHAIN_FILE=cmake/arm-none-eabi.cmake  (Cortex-M0+ by default)
# docs/integration.md has the Pico SDK, ESP-IDF (ports/esp-idf, idf_component.yml)
# and Zephyr (zephyr/module.yml) recipes.

# Under ESP-IDF this directory is a component (components/fxr/): its own
# wrapper, not a CMake project (NOT BUILT HERE; docs/integration.md).
if(ESP_PLATFORM)
  include("${CMAKE_CURRENT_LIST_DIR}/ports/esp-idf/component.cmake")
  return()
endif()

cmake_minimum_required(VERSION 3.13)
project(fxr VERSION 0.1.0 LANGUAGES C)

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  set(_fxr_top ON)
else()
  set(_fxr_top OFF)
endif()

set(FXR_CONFIG_FILE "" CACHE FILEPATH "fxr configuration header (empty: defaults); passed to the core and its users")
option(FXR_FREESTANDING "build the core with -ffreestanding (no implicit libc calls)" ON)
option(FXR_WARNINGS "-Wall -Wextra -pedantic on the core" ON)
option(FXR_WERROR "treat the core's warnings as errors" OFF)
option(FXR_INSTALL "generate fxr's install rules and package config" ${_fxr_top})

# The core's sources, found again whenever the directory changes (files are
# added and removed there; nothing lists them by hand).
file(GLOB FXR_CORE_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/core/src/*.c")
file(GLOB FXR_CORE_HEADERS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/core/include/fxr/*.h")
if(NOT FXR_CORE_SOURCES)
  message(FATAL_ERROR "fxr: no sources in ${CMAKE_CURRENT_SOURCE_DIR}/core/src")
endif()

add_library(fxr STATIC ${FXR_CORE_SOURCES})
add_library(fxr::fxr ALIAS fxr)
set_target_properties(fxr PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
                                     EXPORT_NAME fxr OUTPUT_NAME fxr)
target_include_directories(fxr
  PUBLIC  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/core/include>
          $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/core/src)

# The configuration header is copied into a directory of its own (so its
# include directory exposes nothing else) and named by a PUBLIC definition:
# INTERFACE_COMPILE_DEFINITIONS carries it to every user, in this build and
# from the installed package.
if(FXR_CONFIG_FILE)
  get_filename_component(_fxr_cfg "${FXR_CONFIG_FILE}" ABSOLUTE BASE_DIR "${CMAKE_SOURCE_DIR}")
  if(NOT EXISTS "${_fxr_cfg}" OR IS_DIRECTORY "${_fxr_cfg}")
    message(FATAL_ERROR "fxr: FXR_CONFIG_FILE '${FXR_CONFIG_FILE}': no such file (resolved to ${_fxr_cfg})")
  endif()
  get_filename_component(_fxr_cfg_name "${_fxr_cfg}" NAME)
  if(NOT _fxr_cfg_name MATCHES "^[A-Za-z0-9_.+-]+$")
    message(FATAL_ERROR "fxr: FXR_CONFIG_FILE '${_fxr_cfg_name}': use a plain file name ([A-Za-z0-9_.+-])")
  endif()
  set(_fxr_cfg_dir "${CMAKE_CURRENT_BINARY_DIR}/fxr-config")
  configure_file("${_fxr_cfg}" "${_fxr_cfg_dir}/${_fxr_cfg_name}" COPYONLY)
  target_compile_definitions(fxr PUBLIC "FXR_CONFIG_FILE=\"${_fxr_cfg_name}\"")
  target_include_directories(fxr PUBLIC $<BUILD_INTERFACE:${_fxr_cfg_dir}> $<INSTALL_INTERFACE:include/fxr-config>)
  message(STATUS "fxr: configuration ${_fxr_cfg}")
endif()

if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
  if(FXR_FREESTANDING)
    target_compile_options(fxr PRIVATE -ffreestanding)
    if(CMAKE_C_COMPILER_ID STREQUAL "GNU")
      target_compile_options(fxr PRIVATE -fno-tree-loop-distribute-patterns)
    endif()
  endif()
  if(FXR_WARNINGS)
    target_compile_options(fxr PRIVATE -Wall -Wextra -pedantic)
  endif()
  if(FXR_WERROR)
    target_compile_options(fxr PRIVATE -Werror)
  endif()
endif()

if(FXR_INSTALL)
  include(GNUInstallDirs)
  include(CMakePackageConfigHelpers)
  install(TARGETS fxr EXPORT fxrTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(FILES ${FXR_CORE_HEADERS} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/fxr)
  if(FXR_CONFIG_FILE)
    install(FILES "${_fxr_cfg_dir}/${_fxr_cfg_name}" DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/fxr-config)
  endif()
  set(_fxr_cmakedir ${CMAKE_INSTALL_LIBDIR}/cmake/fxr)
  install(EXPORT fxrTargets NAMESPACE fxr:: DESTINATION ${_fxr_cmakedir})
  configure_package_config_file(cmake/fxrConfig.cmake.in "${CMAKE_CURRENT_BINARY_DIR}/fxrConfig.cmake"
                                INSTALL_DESTINATION ${_fxr_cmakedir})
  write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/fxrConfigVersion.cmake"
                                   COMPATIBILITY SameMinorVersion)
  install(FILES "${CMAKE_CURRENT_BINARY_DIR}/fxrConfig.cmake" "${CMAKE_CURRENT_BINARY_DIR}/fxrConfigVersion.cmake"
          DESTINATION ${_fxr_cmakedir})
endif()
