# A Raspberry Pi Pico firmware drawing a baked scene on an ST7789 240x240
# through ports/template -- NOT BUILT HERE (no Pico SDK on the machine that
# tests fxr; docs/integration.md).
#   build/fxr-bake ports/fw/scenes/cube240.scene cube240 ports/pico/scene   (on the host, once)
#   cmake -S ports/pico -B build-pico -DPICO_SDK_PATH=/path/to/pico-sdk && cmake --build build-pico
# For a scene's pruned configuration, also -DFXR_CONFIG_FILE=ports/pico/scene/cube240_config.h
# with RGB565_BE added to its FXR_FORMATS (the panel's byte order).
cmake_minimum_required(VERSION 3.13)
include(${PICO_SDK_PATH}/external/pico_sdk_import.cmake)
project(fxr_pico C CXX ASM)
pico_sdk_init()

set(FXR_SCENE cube240 CACHE STRING "baked scene name (fxr_scene_NAME)")
set(FXR_SCENE_C ${CMAKE_CURRENT_LIST_DIR}/scene/${FXR_SCENE}_scene.c CACHE FILEPATH "fxr-bake's NAME_scene.c")

# The two lines that bring fxr in:
add_subdirectory(${CMAKE_CURRENT_LIST_DIR}/../.. fxr)
# ... and target_link_libraries(... fxr::fxr) below.

set(T ${CMAKE_CURRENT_LIST_DIR}/../template)
add_executable(fxr_pico ${T}/main.c ${T}/lcd_sink.c ${CMAKE_CURRENT_LIST_DIR}/../linux-lcd/panel.c
               ${CMAKE_CURRENT_LIST_DIR}/board_pico.c ${FXR_SCENE_C})
target_include_directories(fxr_pico PRIVATE ${T} ${CMAKE_CURRENT_LIST_DIR}/../linux-lcd)
target_compile_definitions(fxr_pico PRIVATE TEMPLATE_SCENE=${FXR_SCENE} TEMPLATE_W=240 TEMPLATE_H=240)
target_link_libraries(fxr_pico PRIVATE pico_stdlib hardware_spi hardware_dma fxr::fxr)
pico_add_extra_outputs(fxr_pico)
