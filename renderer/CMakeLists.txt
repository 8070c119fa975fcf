# renderer: the core libraries. No ImGui and no GLFW here (docs/architecture.md); the GL loader is
# libepoxy, which works with EGL (headless) and with the GLFW window the app makes. One folder per
# concern (docs/architecture.md); headers sit beside their sources and are included from the
# project root ("renderer/volume/volume.h").
# Two layers, one folder each way (docs/architecture.md): renderer/gpu/ holds every file that
# touches GL (the context, the ray caster, its views, the movie renderer) and makes tfs_renderer;
# every other folder is the GL-free core, tfs_core (the models, every file format, the CPU ray
# probe, image files), which links no GL. A file's layer is the folder it is saved in;
# cmake/CheckLayers.cmake refuses an include that crosses a layer the wrong way.
file(GLOB_RECURSE TFS_CORE_SOURCES CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} *.cpp)
list(FILTER TFS_CORE_SOURCES EXCLUDE REGEX "^gpu/|^formats/volume/reader_main[.]cpp$")
file(GLOB TFS_GPU_SOURCES CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} gpu/*.cpp)
add_library(tfs_core STATIC ${TFS_CORE_SOURCES})
target_include_directories(tfs_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tfs_core
  PUBLIC glm::glm nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE tfs_warnings PkgConfig::OIIO PkgConfig::LIBAV ZLIB::ZLIB PkgConfig::LIBZIP PkgConfig::PUGIXML
    PkgConfig::BLOSC PkgConfig::ZSTD
    tfs_nifti gdcmMSFF)
target_include_directories(tfs_core SYSTEM PRIVATE ${GDCM_INCLUDE_DIRS})
add_dependencies(tfs_core tfs_check_layers)

add_library(tfs_renderer STATIC ${TFS_GPU_SOURCES})
target_link_libraries(tfs_renderer
  PUBLIC tfs_core PkgConfig::EPOXY
  PRIVATE tfs_warnings PkgConfig::EGL)
file(GLOB TFS_PRESET_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/resources/presets/*.json)
# The ray caster's shader, assembled from its chunks in this order (a message "N:L" from the GLSL
# compiler names line L of chunk N, counting the header as 0).
set(RAYCAST_CHUNKS header interface filtering bricks sampling channels classification light
  shading compositing skipping march light_pass)
list(TRANSFORM RAYCAST_CHUNKS PREPEND ${PROJECT_SOURCE_DIR}/resources/shaders/raycast/)
list(TRANSFORM RAYCAST_CHUNKS APPEND .glsl)
set(RAYCAST_FRAG ${CMAKE_CURRENT_BINARY_DIR}/shaders/raycast.frag)
string(REPLACE ";" "|" raycast_chunk_list "${RAYCAST_CHUNKS}")
add_custom_command(
  OUTPUT ${RAYCAST_FRAG}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/shaders
  COMMAND ${CMAKE_COMMAND} -DOUT=${RAYCAST_FRAG} "-DFILES=${raycast_chunk_list}"
    -P ${PROJECT_SOURCE_DIR}/cmake/assemble_shader.cmake
  DEPENDS ${RAYCAST_CHUNKS} ${PROJECT_SOURCE_DIR}/cmake/assemble_shader.cmake
  COMMENT "Assembling raycast.frag from its chunks"
  VERBATIM)
tfs_embed_resources(TARGET tfs_core NAMESPACE tfs FILES
  ${PROJECT_SOURCE_DIR}/resources/shaders/fullscreen.vert
  ${RAYCAST_FRAG}
  ${TFS_PRESET_FILES})

# The isolated reader (formats/volume/isolated.h): GDCM and OpenVDB run in this helper, exec'd
# for each load, so that an abort inside them ends it and not the app. Found beside the
# executable (install it there), through $TFS_READER, or in this build tree.
add_executable(tfs-reader formats/volume/reader_main.cpp)
target_link_libraries(tfs-reader PRIVATE tfs_core tfs_warnings)
target_compile_definitions(tfs_core PRIVATE
  TFS_READER_BUILD_PATH="${CMAKE_CURRENT_BINARY_DIR}/tfs-reader")
