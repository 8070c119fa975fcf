# Small programs the scripts and the CLI tests run (not shipped, not tests themselves).
# Reads a pixel of an image, for the CLI tests (which check values, not only exit codes).
add_executable(tfs_image_probe image_probe.cpp)
target_link_libraries(tfs_image_probe PRIVATE tfs_warnings PkgConfig::OIIO)
# Converts a TF file of another tool to a preset, for scripts/convert-slicer-presets.
add_executable(tfs_convert_tf convert_tf.cpp)
target_link_libraries(tfs_convert_tf PRIVATE tfs_core tfs_warnings)
# Writes a scene's volume and TF as the VTK peer reads them, for scripts/measure/*-vtk*.
add_executable(tfs_peer_export peer_export.cpp)
target_link_libraries(tfs_peer_export PRIVATE tfs_core tfs_warnings)
# Writes a volume as raw voxels, for the lean GPU benchmark (scripts/measure/gpu-bench).
add_executable(tfs_volume_to_raw volume_to_raw.cpp)
target_link_libraries(tfs_volume_to_raw PRIVATE tfs_core tfs_warnings)
# Writes a series' steps as one 4D raw NRRD, for scripts/measure/series-bench.
add_executable(tfs_series_to_nrrd series_to_nrrd.cpp)
target_link_libraries(tfs_series_to_nrrd PRIVATE tfs_core tfs_warnings)
