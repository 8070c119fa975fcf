# app: the tfstudio executable (command line now; the GUI wires ui/ and renderer/ here).
add_library(tfs_app_options STATIC render_options.cpp)
target_include_directories(tfs_app_options PUBLIC .)
target_link_libraries(tfs_app_options PUBLIC tfs_renderer CLI11::CLI11 PRIVATE tfs_warnings)

add_executable(tfstudio main.cpp gui.cpp persist.cpp)
target_link_libraries(tfstudio PRIVATE tfs_app_options tfs_renderer tfs_ui PkgConfig::GLFW PkgConfig::IMGUI
  ${CMAKE_DL_LIBS} tfs_warnings)
