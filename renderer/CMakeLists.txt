# renderer: the core library. No ImGui and no GLFW here (see STYLE.md); the GL loader is libepoxy,
# which works with EGL (headless) and with the GLFW window the app makes.
add_library(tfs_renderer STATIC
  src/camera.cpp
  src/cpu_reference.cpp
  src/gl.cpp
  src/headless_context.cpp
  src/image_io.cpp
  src/image_stack.cpp
  src/preset_io.cpp
  src/preset_library.cpp
  src/progressive_view.cpp
  src/ray_caster.cpp
  src/tf_formats.cpp
  src/transfer_function.cpp
  src/volume.cpp
  src/volume_formats.cpp
  src/volume_io.cpp)
target_include_directories(tfs_renderer PUBLIC include)
target_link_libraries(tfs_renderer
  PUBLIC glm::glm nlohmann_json::nlohmann_json PkgConfig::EPOXY
  PRIVATE tfs_warnings PkgConfig::OIIO ZLIB::ZLIB PkgConfig::EGL PkgConfig::LIBZIP PkgConfig::PUGIXML
    tfs_nifti gdcmMSFF)
target_include_directories(tfs_renderer SYSTEM PRIVATE ${GDCM_INCLUDE_DIRS})
file(GLOB TFS_PRESET_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/resources/presets/*.json)
tfs_embed_resources(TARGET tfs_renderer NAMESPACE tfs FILES
  ${PROJECT_SOURCE_DIR}/resources/shaders/fullscreen.vert
  ${PROJECT_SOURCE_DIR}/resources/shaders/raycast.frag
  ${TFS_PRESET_FILES})
