# app: the tfstudio executable. The command line (render, bench, info) always builds; the GUI
# (GLFW + Dear ImGui, wiring ui/ and renderer/) only with TFS_BUILD_GUI.
add_library(tfs_app_options STATIC channel_options.cpp render_options.cpp tf_argument.cpp
  user_folders.cpp)
target_include_directories(tfs_app_options PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tfs_app_options PUBLIC tfs_core CLI11::CLI11 PRIVATE tfs_warnings)

add_executable(tfstudio main.cpp cmd_bench.cpp cmd_gui.cpp cmd_movie.cpp cmd_presets.cpp
  cmd_probe.cpp cmd_render.cpp cmd_slice.cpp cmd_convert.cpp cmd_stream.cpp cmd_play_bench.cpp)
add_dependencies(tfstudio tfs-reader)  # the isolated reader it runs (renderer/)
target_link_libraries(tfstudio PRIVATE tfs_app_options tfs_renderer tfs_warnings)
if(TFS_BUILD_GUI)
  # What the GUI remembers and where (a library so that tests reach it).
  add_library(tfs_gui_state STATIC autosave.cpp document.cpp input_queue.cpp inspector_controller.cpp channels_controller.cpp keyframes_controller.cpp labels_controller.cpp persist.cpp slice_views.cpp test_hooks.cpp preset_shelf.cpp
    soak_driver.cpp)
  target_link_libraries(tfs_gui_state PUBLIC tfs_ui tfs_core tfs_app_options PRIVATE tfs_warnings)
  # The window, its frame loop and controllers (GLFW, ImGui, GL), wiring the document and ui/.
  add_library(tfs_gui STATIC background_load.cpp gui.cpp gui_animation.cpp gui_app.cpp gui_channels.cpp gui_dialogs.cpp gui_labels.cpp gui_slices.cpp gui_input.cpp
    gui_inspector.cpp gui_panels.cpp movie_export.cpp gui_presets.cpp gui_scene.cpp gui_soak.cpp gui_time.cpp gui_view.cpp)
  target_link_libraries(tfs_gui PUBLIC tfs_gui_state tfs_app_options tfs_renderer tfs_ui
    PkgConfig::GLFW PkgConfig::IMGUI ${CMAKE_DL_LIBS} PRIVATE tfs_warnings)
  target_compile_definitions(tfstudio PRIVATE TFS_HAVE_GUI=1)
  target_link_libraries(tfstudio PRIVATE tfs_gui)
endif()
