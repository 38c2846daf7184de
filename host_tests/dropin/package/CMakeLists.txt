# Consumer 2: fxr installed (cmake --install) into a prefix and found with
# find_package (CMAKE_PREFIX_PATH or fxr_DIR points at it).
cmake_minimum_required(VERSION 3.13)
project(fxr_consumer_package C)
find_package(fxr 0.1 REQUIRED)
include(${CMAKE_CURRENT_LIST_DIR}/../fw_image.cmake)   # target_link_libraries(... fxr::fxr)
if(fxr_CONFIG_FILE)
  target_compile_definitions(fw_${FW_SCENE} PRIVATE FW_EXPECT_CONFIG)
endif()
message(STATUS "consumer: fxr ${fxr_VERSION} from ${fxr_DIR}, configuration '${fxr_CONFIG_FILE}'")
