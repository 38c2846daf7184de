# fxr as an ESP-IDF component -- NOT BUILT HERE (no ESP-IDF on the machine
# that tests fxr; docs/integration.md).  The repository's top-level
# CMakeLists.txt includes this file when ESP-IDF processes it
# (ESP_PLATFORM), so a clone or submodule at components/fxr/ of an IDF
# project, or the component manager (idf_component.yml at the top), makes
# `fxr` a component: REQUIRES fxr, then #include "fxr/fxr.h".
# Options: set FXR_CONFIG_FILE (a cache variable, e.g. in the project's
# CMakeLists.txt before include($ENV{IDF_PATH}/tools/cmake/project.cmake))
# to a configuration header; every component that REQUIRES fxr sees the
# same definition.
get_filename_component(_fxr_root "${CMAKE_CURRENT_LIST_DIR}/../.." ABSOLUTE)
file(GLOB _fxr_srcs "${_fxr_root}/core/src/*.c")
idf_component_register(SRCS ${_fxr_srcs}
                       INCLUDE_DIRS "${_fxr_root}/core/include"
                       PRIV_INCLUDE_DIRS "${_fxr_root}/core/src")
if(FXR_CONFIG_FILE)
  get_filename_component(_fxr_cfg "${FXR_CONFIG_FILE}" ABSOLUTE BASE_DIR "${CMAKE_SOURCE_DIR}")
  if(NOT EXISTS "${_fxr_cfg}")
    message(FATAL_ERROR "fxr: FXR_CONFIG_FILE '${FXR_CONFIG_FILE}': no such file (resolved to ${_fxr_cfg})")
  endif()
  get_filename_component(_fxr_cfg_dir "${_fxr_cfg}" DIRECTORY)
  get_filename_component(_fxr_cfg_name "${_fxr_cfg}" NAME)
  target_include_directories(${COMPONENT_LIB} PUBLIC "${_fxr_cfg_dir}")
  target_compile_definitions(${COMPONENT_LIB} PUBLIC "FXR_CONFIG_FILE=\"${_fxr_cfg_name}\"")
endif()
# The core is integer-only C99 and calls no libc; GCC must not turn its
# loops into memset/memcpy calls behind its back either (newlib has them,
# but the core's promise is "no libc").
target_compile_options(${COMPONENT_LIB} PRIVATE -fno-tree-loop-distribute-patterns)
