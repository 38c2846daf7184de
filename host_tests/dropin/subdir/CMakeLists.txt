# Consumer 1: fxr as a subdirectory (the way a firmware repo vendors it, or
# FetchContent): two lines.
cmake_minimum_required(VERSION 3.13)
project(fxr_consumer_subdir C)
add_subdirectory(${FXR_SRC} fxr)             # fxr's CMakeLists.txt: target fxr::fxr
include(${CMAKE_CURRENT_LIST_DIR}/../fw_image.cmake)   # target_link_libraries(... fxr::fxr)
if(FXR_CONFIG_FILE)
  target_compile_definitions(fw_${FW_SCENE} PRIVATE FW_EXPECT_CONFIG)
endif()
