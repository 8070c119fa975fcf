# ui: Dear ImGui widgets. They edit a TransferFunction& and RenderSettings& (and the camera) and
# return whether anything changed; no GL calls here (ImGui's backends live in app/).
add_library(tfs_ui STATIC animation_panel.cpp labels_panel.cpp key_bindings.cpp orientation_marker.cpp tf_editor.cpp tf_editor_colour_bar.cpp tf_editor_2d.cpp tf_editor_inspector.cpp tf_editor_toolbar.cpp tf_history.cpp ray_inspector.cpp settings_panel.cpp crop_handles.cpp file_dialog.cpp preset_browser.cpp ui_font.cpp draw_util.cpp text_clipping.cpp)
target_include_directories(tfs_ui PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tfs_ui PUBLIC tfs_core PkgConfig::IMGUI PRIVATE tfs_warnings)
