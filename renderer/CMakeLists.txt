# renderer: the core libraries. No ImGui and no GLFW here (docs/architecture.md); the GL loader is
# libepoxy, which works with EGL (headless) and with the GLFW window the app makes. One folder per
# concern (docs/architecture.md); headers sit beside their sources and are included from the
# project root ("renderer/volume/volume.h").
# Two layers (docs/architecture.md): tfs_core is GL-free (the models, every file format, the
# CPU ray probe, image files) and links no GL; tfs_renderer adds the GL context and the ray
# caster. cmake/CheckLayers.cmake refuses an include that crosses a layer the wrong way.
add_library(tfs_core STATIC
  core/checked_number.cpp
  core/output_file.cpp
  formats/labels/label_io.cpp
  formats/scene/animation.cpp
  formats/scene/paraview_export.cpp
  formats/scene/python_literal.cpp
  formats/scene/scene_io.cpp
  formats/tf/color_space.cpp
  formats/tf/import_util.cpp
  formats/tf/imagevis3d_2dt.cpp
  formats/tf/paraview.cpp
  formats/tf/preset_io.cpp
  formats/tf/preset_library.cpp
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
  image/image_diff.cpp
  image/image_io.cpp
  image/movie_file.cpp
  render/bricks.cpp
  render/camera.cpp
  render/light.cpp
  render/light_volume.cpp
  render/classification.cpp
  render/compare_choice.cpp
  render/setting_fields.cpp
  render/slice.cpp
  render/shader_variant.cpp
  render/empty_space.cpp
  render/probe_light.cpp
  render/probe_classifier.cpp
  render/ray_probe.cpp
  render/table_lookup.cpp
  tf/preintegration.cpp
  tf/tf_blend.cpp
  tf/transfer_function.cpp
  tf/gradient_classification.cpp
  volume/labels.cpp
  volume/synthetic.cpp
  volume/volume.cpp)
target_include_directories(tfs_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tfs_core
  PUBLIC glm::glm nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE tfs_warnings PkgConfig::OIIO PkgConfig::LIBAV ZLIB::ZLIB PkgConfig::LIBZIP PkgConfig::PUGIXML
    tfs_nifti gdcmMSFF)
target_include_directories(tfs_core SYSTEM PRIVATE ${GDCM_INCLUDE_DIRS})
add_dependencies(tfs_core tfs_check_layers)

add_library(tfs_renderer STATIC
  gl/gl.cpp
  gl/headless_context.cpp
  render/movie.cpp
  render/program_cache.cpp
  render/ray_caster.cpp
  render/progressive_view.cpp
  render/compare_view.cpp
  render/volume_texture.cpp)
target_link_libraries(tfs_renderer
  PUBLIC tfs_core PkgConfig::EPOXY
  PRIVATE tfs_warnings PkgConfig::EGL)
file(GLOB TFS_PRESET_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/resources/presets/*.json)
# The ray caster's shader, assembled from its chunks in this order (a message "N:L" from the GLSL
# compiler names line L of chunk N, counting the header as 0).
set(RAYCAST_CHUNKS header interface filtering bricks sampling classification light shading
  compositing skipping march light_pass)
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
