# tests/unit needs no GL (it links tfs_core alone, so it runs where there is no EGL); tests/gl needs an EGL context (label "gl"); tests/cli drives the binary.
include(GoogleTest)
set(TFS_TEST_OUTPUT_DIR ${CMAKE_BINARY_DIR}/test-output)
# Other tools' TF files (tests/fixtures/tf/README.md has their origins and licences).
set(TFS_TF_FIXTURES ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/tf)
file(MAKE_DIRECTORY ${TFS_TEST_OUTPUT_DIR})

# The CPU reference of the optical model (double precision, per ray): an oracle for the tests,
# not shipped in the app.
add_library(tfs_reference STATIC support/cpu_reference.cpp)
target_include_directories(tfs_reference PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tfs_reference PUBLIC tfs_core PRIVATE tfs_warnings)
# Small DICOM files written through GDCM, for the orientation and hostile-input tests.
add_library(tfs_test_dicom STATIC support/dicom_writer.cpp)
target_include_directories(tfs_test_dicom PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(tfs_test_dicom SYSTEM PRIVATE ${GDCM_INCLUDE_DIRS})
target_link_libraries(tfs_test_dicom PUBLIC glm::glm PRIVATE gdcmMSFF tfs_warnings)

add_executable(tfs_unit_tests
  unit/test_transfer_function.cpp
  unit/test_preset_io.cpp
  unit/test_gradient_tf.cpp
  unit/test_volume_io.cpp
  unit/test_cpu_reference.cpp
  unit/test_camera.cpp
  unit/test_light.cpp
  unit/test_volume_formats.cpp
  unit/test_tf_formats.cpp
  unit/test_image_stack.cpp
  unit/test_scene_io.cpp
  unit/test_animation.cpp
  unit/test_slice.cpp
  unit/test_labels.cpp
  unit/test_hostile_input.cpp
  unit/test_bricks.cpp
  unit/test_preintegration.cpp
  unit/test_empty_space.cpp
  unit/test_input_rules.cpp
  unit/test_setting_fields.cpp
  unit/test_color_space.cpp
  unit/test_ome_zarr.cpp
  unit/test_paged.cpp
  unit/test_time_series.cpp)
target_link_libraries(tfs_unit_tests PRIVATE tfs_core tfs_app_options tfs_reference tfs_test_dicom tfs_warnings GTest::gtest_main ZLIB::ZLIB PkgConfig::LIBZIP
  PkgConfig::OIIO)
target_compile_definitions(tfs_unit_tests PRIVATE TFS_TEST_OUTPUT_DIR="${TFS_TEST_OUTPUT_DIR}"
  TFS_TF_FIXTURES="${TFS_TF_FIXTURES}"
  TFS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(tfs_unit_tests tfs-reader)
# Labels: ctest -L takes a regular expression, and gtest_discover_tests cannot give a test two
# labels, so a name carries both: unit-quick matches -L unit and -L quick, gui-gl -L gui and -L gl.
# quick: the unit tests that start no reader process and read no sample (scripts/test --quick).
set(TFS_SLOW_UNIT_TESTS "HostileDicom.*:Dicom.*:OpenVdb.*:Samples.*:OmeZarrPython.*")
gtest_discover_tests(tfs_unit_tests TEST_FILTER "-${TFS_SLOW_UNIT_TESTS}"
  PROPERTIES LABELS unit-quick DISCOVERY_TIMEOUT 60)
gtest_discover_tests(tfs_unit_tests TEST_FILTER "${TFS_SLOW_UNIT_TESTS}"
  PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

add_executable(tfs_gl_tests
  gl/gl_test_support.cpp
  gl/test_channels.cpp
  gl/test_paged.cpp
  gl/test_series.cpp
  gl/test_closed_forms.cpp
  gl/test_gradient_classification.cpp
  gl/test_shadows.cpp
  gl/test_shadow_volume.cpp
  gl/test_reference.cpp
  gl/test_baselines.cpp
  gl/test_tf_fixtures_render.cpp
  gl/test_views.cpp
  gl/test_orientation.cpp
  gl/test_faults.cpp
  gl/test_ray_probe.cpp
  gl/test_bricks.cpp
  gl/test_preintegrated.cpp
  gl/test_labels.cpp
  gl/test_shader_variants.cpp)
target_link_libraries(tfs_gl_tests PRIVATE tfs_renderer tfs_reference tfs_test_dicom tfs_warnings GTest::gtest_main
  PkgConfig::OIIO)
target_compile_definitions(tfs_gl_tests PRIVATE TFS_TEST_OUTPUT_DIR="${TFS_TEST_OUTPUT_DIR}"
  TFS_TF_FIXTURES="${TFS_TF_FIXTURES}"
  TFS_BASELINE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/gl/baselines" TFS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(tfs_gl_tests PROPERTIES LABELS gl DISCOVERY_TIMEOUT 60)

add_test(NAME cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cli.sh $<TARGET_FILE:tfstudio>
  ${TFS_TEST_OUTPUT_DIR}/cli ${PROJECT_SOURCE_DIR} $<TARGET_FILE:tfs_image_probe>)
set_tests_properties(cli PROPERTIES LABELS "cli;gl")
add_test(NAME cli_series COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_series.sh
  $<TARGET_FILE:tfstudio> ${TFS_TEST_OUTPUT_DIR}/cli_series ${PROJECT_SOURCE_DIR}
  $<TARGET_FILE:tfs_image_probe>)
set_tests_properties(cli_series PROPERTIES LABELS "cli;gl")
add_test(NAME cli_movie COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_movie.sh $<TARGET_FILE:tfstudio>
  ${TFS_TEST_OUTPUT_DIR}/cli_movie $<TARGET_FILE:tfs_image_probe>)
set_tests_properties(cli_movie PROPERTIES LABELS "cli;gl")
add_test(NAME cli_robustness COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_robustness.sh
  $<TARGET_FILE:tfstudio> ${TFS_TEST_OUTPUT_DIR}/cli-robustness ${PROJECT_SOURCE_DIR}
  $<TARGET_FILE:tfs_image_probe>)
set_tests_properties(cli_robustness PROPERTIES LABELS "cli;gl")
add_test(NAME cli_robustness_jobs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_robustness_jobs.sh
  $<TARGET_FILE:tfstudio> ${TFS_TEST_OUTPUT_DIR}/cli-robustness-jobs $<TARGET_FILE:tfs_image_probe>)
set_tests_properties(cli_robustness_jobs PROPERTIES LABELS "cli;gl")
# The lean GPU benchmark's whole path (prepare, run, the JSON) at 96x54 on this machine's GL, so
# that the script a lent machine runs cannot rot.
add_test(NAME gpu_bench_local COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/measure/gpu-bench local
  ${CMAKE_BINARY_DIR})
set_tests_properties(gpu_bench_local PROPERTIES LABELS "cli;gl"
  ENVIRONMENT "TFS_GPU_BENCH_DIR=${TFS_TEST_OUTPUT_DIR}/gpu-bench;OUT=${TFS_TEST_OUTPUT_DIR}/gpu-bench-out")
# The ParaView hand-off: the exported script rendered by pvbatch on 1 and 2 MPI ranks.
add_test(NAME paraview COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/paraview/test_export_paraview.sh
  $<TARGET_FILE:tfstudio> ${TFS_TEST_OUTPUT_DIR}/paraview ${PROJECT_SOURCE_DIR}
  $<TARGET_FILE:tfs_image_probe>)
set_tests_properties(paraview PROPERTIES LABELS "paraview;slow")

if(TFS_BUILD_GUI)
  add_executable(tfs_ui_tests ui/test_tf_editor.cpp ui/test_tf_editor_2d.cpp ui/test_preset_browser.cpp ui/test_file_dialog.cpp ui/test_key_bindings.cpp ui/test_persist.cpp
    ui/test_orientation_marker.cpp ui/test_ray_inspector.cpp ui/test_draw_util.cpp ui/test_document.cpp
    ui/test_text_clipping.cpp ui/test_input_queue.cpp ui/test_crop_handles.cpp
    ui/test_animation_panel.cpp ui/test_labels_panel.cpp ui/test_autosave.cpp ui/test_preset_shelf.cpp
    ui/test_inspector_controller.cpp ui/test_labels_controller.cpp ui/test_channels_controller.cpp
    ui/test_keyframes_controller.cpp ui/test_slice_views.cpp
    ui/test_test_hooks.cpp ui/test_settings_panel.cpp)
  target_link_libraries(tfs_ui_tests PRIVATE tfs_ui tfs_renderer tfs_gui_state tfs_warnings GTest::gtest_main)
  target_compile_definitions(tfs_ui_tests PRIVATE TFS_TEST_OUTPUT_DIR="${TFS_TEST_OUTPUT_DIR}"
    TFS_TF_FIXTURES="${TFS_TF_FIXTURES}")
  gtest_discover_tests(tfs_ui_tests PROPERTIES LABELS ui-quick DISCOVERY_TIMEOUT 60)

  add_executable(tfs_gui_tests gui/test_gui.cpp gui/test_gui_animation.cpp gui/test_gui_session.cpp
    gui/test_gui_slices.cpp)
  target_link_libraries(tfs_gui_tests PRIVATE tfs_renderer tfs_warnings GTest::gtest_main)
  target_compile_definitions(tfs_gui_tests PRIVATE TFS_TEST_OUTPUT_DIR="${TFS_TEST_OUTPUT_DIR}"
    TFS_APP="$<TARGET_FILE:tfstudio>" TFS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(tfs_gui_tests tfstudio)
  gtest_discover_tests(tfs_gui_tests PROPERTIES LABELS gui-gl DISCOVERY_TIMEOUT 60)
endif()


# Fuzz targets (tests/fuzz): the replay build runs every kept finding and seed once, as a test;
# with TFS_FUZZ (clang) the same source is the libFuzzer binary scripts/fuzz runs.
add_executable(tfs_fuzz_replay fuzz/fuzz_targets.cpp)
add_dependencies(tfs_fuzz_replay tfs-reader)
target_link_libraries(tfs_fuzz_replay PRIVATE tfs_core tfs_warnings)
file(GLOB TFS_FUZZ_INPUT_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/regressions/*
  ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/seeds/*)
foreach(dir ${TFS_FUZZ_INPUT_DIRS})
  if(IS_DIRECTORY ${dir})
    get_filename_component(target ${dir} NAME)
    get_filename_component(kind ${dir} DIRECTORY)
    get_filename_component(kind ${kind} NAME)
    set(expect "")
    if(kind STREQUAL "seeds")
      set(expect "--expect-valid")
    endif()
    add_test(NAME fuzz_${kind}_${target} COMMAND tfs_fuzz_replay ${target} ${expect} ${dir})
    set_tests_properties(fuzz_${kind}_${target} PROPERTIES LABELS unit)
  endif()
endforeach()
if(TFS_FUZZ)
  add_executable(tfs_fuzz fuzz/fuzz_targets.cpp)
  target_compile_definitions(tfs_fuzz PRIVATE TFS_LIBFUZZER=1)
  target_link_libraries(tfs_fuzz PRIVATE tfs_core tfs_warnings)
  target_link_options(tfs_fuzz PRIVATE -fsanitize=fuzzer)
endif()

# The layer check refuses a ui/ source that includes a GL header and a core source that includes
# the GPU layer (the fixture tree), and passes
# on the sources as they are.
add_test(NAME layers_refuse_a_forbidden_include COMMAND ${CMAKE_COMMAND}
  -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/layers -P ${PROJECT_SOURCE_DIR}/cmake/CheckLayers.cmake)
set_tests_properties(layers_refuse_a_forbidden_include PROPERTIES LABELS unit-quick
  PASS_REGULAR_EXPRESSION "ui/forbidden.cpp: #include epoxy/gl.h: ui/ edits models")
add_test(NAME layers_keep_gl_out_of_the_core COMMAND ${CMAKE_COMMAND}
  -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/layers -P ${PROJECT_SOURCE_DIR}/cmake/CheckLayers.cmake)
set_tests_properties(layers_keep_gl_out_of_the_core PROPERTIES LABELS unit-quick
  PASS_REGULAR_EXPRESSION "renderer/volume/forbidden.cpp: #include renderer/gpu/ray_caster.h: the GL-free core")
# The size rules: no source file over 600 lines, no function over 100, shaders and tests too; the
# fixture shows that a long GLSL function is found.
add_test(NAME sizes_hold COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/check-sizes
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(sizes_hold PROPERTIES LABELS unit-quick)
add_test(NAME sizes_refuse_a_long_function COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/check-sizes
  ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/sizes/long_function.glsl)
set_tests_properties(sizes_refuse_a_long_function PROPERTIES LABELS unit-quick
  PASS_REGULAR_EXPRESSION "long_function.glsl:4: a function of 103 lines")
add_test(NAME layers_hold COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}
  -P ${PROJECT_SOURCE_DIR}/cmake/CheckLayers.cmake)
set_tests_properties(layers_hold PROPERTIES LABELS unit-quick)
