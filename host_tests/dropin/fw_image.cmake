# The consumer image shared by host_tests/dropin/subdir and .../package: the
# firmware example loop of ports/fw (main.c + examples/scene.c) drawing one
# baked scene, linked against fxr::fxr however the project found it.  It
# prints the line `fxr example=NAME frames=N crc=...` that the repo's own
# build prints (build/fw/host/NAME), which host_tests/dropin/cmake-test
# compares.  Cache variables (set by cmake-test):
#   FXR_SRC        the fxr checkout (ports/fw sources)
#   FW_SCENE       baked scene name; FW_SCENE_C its NAME_scene.c (fxr-bake)
#   FW_SCENE_W/H   its size; FW_FRAMES frames per run
#   FW_PLATFORM    host | cortex-m (ports/cortex-m startup + microbit.ld)
foreach(v FXR_SRC FW_SCENE FW_SCENE_C FW_SCENE_W FW_SCENE_H FW_FRAMES FW_PLATFORM)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "consumer: -D${v}=... is required (host_tests/dropin/cmake-test sets it)")
  endif()
endforeach()

set(_fw ${FXR_SRC}/ports/fw)
add_executable(fw_${FW_SCENE}
  ${_fw}/main.c ${_fw}/crc32.c ${_fw}/stack.c ${_fw}/examples/scene.c
  ${FW_SCENE_C} ${CMAKE_CURRENT_LIST_DIR}/tab.c)
set_target_properties(fw_${FW_SCENE} PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
target_include_directories(fw_${FW_SCENE} PRIVATE ${_fw})
target_compile_definitions(fw_${FW_SCENE} PRIVATE
  FW_SCENE=${FW_SCENE} FW_SCENE_W=${FW_SCENE_W} FW_SCENE_H=${FW_SCENE_H}
  FXR_FW_MAX_WIDTH=${FW_SCENE_W} FXR_FW_SCRATCH_BYTES=1024 FXR_FW_FRAMES=${FW_FRAMES}
  FXR_FW_EXAMPLE=fxr_example_${FW_SCENE})
# The one line that makes it an fxr user:
target_link_libraries(fw_${FW_SCENE} PRIVATE fxr::fxr)

if(FW_PLATFORM STREQUAL "host")
  target_sources(fw_${FW_SCENE} PRIVATE ${_fw}/host_main.c)
elseif(FW_PLATFORM STREQUAL "cortex-m")
  target_sources(fw_${FW_SCENE} PRIVATE ${FXR_SRC}/ports/cortex-m/startup.c
                 ${FXR_SRC}/ports/cortex-m/semihost.c ${_fw}/fw_report.c)
  target_compile_definitions(fw_${FW_SCENE} PRIVATE FXR_FW_TARGET="cmake-m0plus")
  target_compile_options(fw_${FW_SCENE} PRIVATE -ffreestanding -fno-tree-loop-distribute-patterns)
  target_link_options(fw_${FW_SCENE} PRIVATE -nostdlib -L${FXR_SRC}/ports/cortex-m -Tmicrobit.ld
                      -Wl,--no-warn-rwx-segments)
  target_link_libraries(fw_${FW_SCENE} PRIVATE gcc)
  set_target_properties(fw_${FW_SCENE} PROPERTIES SUFFIX ".elf")
else()
  message(FATAL_ERROR "consumer: FW_PLATFORM '${FW_PLATFORM}': host or cortex-m")
endif()
