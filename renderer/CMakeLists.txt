# renderer: the core library. No ImGui and no GLFW here (see STYLE.md); the GL loader is libepoxy,
# which works with EGL (headless) and with the GLFW window the app makes. One folder per concern
# (README "Layout"); headers sit beside their sources and are included from the project root
# ("renderer/volume/volume.h").
add_library(tfs_renderer STATIC
  core/checked_number.cpp
  core/output_file.cpp
  formats/scene/paraview_export.cpp
  formats/scene/python_literal.cpp
  formats/scene/scene_io.cpp
  formats/tf/import_util.cpp
  formats/tf/paraview.cpp
  formats/tf/preset_io.cpp
  formats/tf/tf_export.cpp
  formats/tf/tf_formats.cpp
  formats/volume/dicom.cpp
  formats/volume/image_stack.cpp
  formats/volume/invesalius.cpp
  formats/volume/io_util.cpp
  formats/volume/isolated.cpp
  formats/volume/metaimage.cpp
  formats/volume/nifti.cpp
  formats/volume/nrrd.cpp
  formats/volume/numpy.cpp
  formats/volume/openvdb.cpp
  formats/volume/raw.cpp
  formats/volume/volume_loader.cpp
  gl/gl.cpp
  gl/headless_context.cpp
  image/image_diff.cpp
  image/image_io.cpp
  render/bricks.cpp
  render/camera.cpp
  render/compare_view.cpp
  render/empty_space.cpp
  render/progressive_view.cpp
  render/ray_caster.cpp
  render/ray_probe.cpp
  tf/preintegration.cpp
  tf/preset_library.cpp
  tf/transfer_function.cpp
  volume/synthetic.cpp
  volume/volume.cpp)
target_include_directories(tfs_renderer PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tfs_renderer
  PUBLIC glm::glm nlohmann_json::nlohmann_json PkgConfig::EPOXY Threads::Threads
  PRIVATE tfs_warnings PkgConfig::OIIO ZLIB::ZLIB PkgConfig::EGL PkgConfig::LIBZIP PkgConfig::PUGIXML
    tfs_nifti gdcmMSFF)
target_include_directories(tfs_renderer SYSTEM PRIVATE ${GDCM_INCLUDE_DIRS})
file(GLOB TFS_PRESET_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/resources/presets/*.json)
tfs_embed_resources(TARGET tfs_renderer NAMESPACE tfs FILES
  ${PROJECT_SOURCE_DIR}/resources/shaders/fullscreen.vert
  ${PROJECT_SOURCE_DIR}/resources/shaders/raycast.frag
  ${TFS_PRESET_FILES})

# The isolated reader (formats/volume/isolated.h): GDCM and OpenVDB run in this helper, exec'd
# for each load, so that an abort inside them ends it and not the app. Found beside the
# executable (install it there), through $TFS_READER, or in this build tree.
add_executable(tfs-reader formats/volume/reader_main.cpp)
target_link_libraries(tfs-reader PRIVATE tfs_renderer tfs_warnings)
target_compile_definitions(tfs_renderer PRIVATE
  TFS_READER_BUILD_PATH="${CMAKE_CURRENT_BINARY_DIR}/tfs-reader")
