# TF Studio: direct volume rendering with an exact emission-absorption ray caster.
cmake_minimum_required(VERSION 3.22)
project(tfstudio VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(TFS_STRICT "Treat warnings as errors (on in scripts/test)" OFF)
option(TFS_BUILD_TESTS "Build the tests" ON)
option(TFS_BUILD_GUI "Build the GLFW/ImGui application" ON)

option(TFS_SANITIZE "Build everything with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(TFS_FUZZ "Build the libFuzzer targets (clang; implies coverage instrumentation)" OFF)
if(TFS_SANITIZE)
  # Any report fails: no recovery from UB, frames kept for readable stacks.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
    -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(TFS_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "TFS_FUZZ needs clang (libFuzzer): configure with CXX=clang++-14")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

add_library(tfs_warnings INTERFACE)
target_compile_options(tfs_warnings INTERFACE -Wall -Wextra -Wshadow -Wnon-virtual-dtor -Wpedantic)
if(TFS_STRICT)
  target_compile_options(tfs_warnings INTERFACE -Werror)
endif()

find_package(PkgConfig REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(nlohmann_json 3.10 CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)
# Debian 12's OpenImageIOConfig.cmake names /usr/include/opencv4 even without OpenCV installed;
# its pkg-config file is correct, so use that.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
pkg_check_modules(PUGIXML REQUIRED IMPORTED_TARGET pugixml)
# OME-Zarr chunks: the compressors' own libraries (renderer/formats/volume/zarr.h).
pkg_check_modules(BLOSC REQUIRED IMPORTED_TARGET blosc)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
# Movies: H.264 in MP4 through FFmpeg's libraries (renderer/image/movie_file.h).
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavformat libavcodec libswscale libavutil)
# Debian 12's NIFTIConfig.cmake points at /usr/lib/libznz.so.3.0.0, which the package installs
# under the multiarch folder; find the libraries directly.
find_path(NIFTI_INCLUDE_DIR nifti2_io.h PATH_SUFFIXES nifti REQUIRED)
find_library(NIFTI2_LIBRARY nifti2 REQUIRED)
find_library(ZNZ_LIBRARY znz REQUIRED)
add_library(tfs_nifti INTERFACE)
target_include_directories(tfs_nifti SYSTEM INTERFACE ${NIFTI_INCLUDE_DIR} ${NIFTI_INCLUDE_DIR}/..)
target_link_libraries(tfs_nifti INTERFACE ${NIFTI2_LIBRARY} ${ZNZ_LIBRARY} ZLIB::ZLIB m)
find_package(GDCM CONFIG REQUIRED)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
if(TFS_BUILD_GUI)
  pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
endif()

include(cmake/EmbedResources.cmake)

# The layers (cmake/CheckLayers.cmake): checked at every build, before the libraries compile.
add_custom_target(tfs_check_layers
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/CheckLayers.cmake
  COMMENT "Checking the layers' includes")
add_subdirectory(renderer)
if(TFS_BUILD_GUI)
  add_subdirectory(ui)
endif()
add_subdirectory(app)

if(TFS_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tools)
  add_subdirectory(tests)
  add_subdirectory(bench)
endif()
