# The layers of docs/architecture.md, enforced: every #include in renderer/ and ui/ is checked
# against the folders it may not reach. Runs at each build (target tfs_check_layers, which the
# libraries depend on), so a forbidden include fails the build with the file, the line and the
# rule. Usage: cmake -DROOT=SOURCE_DIR -P cmake/CheckLayers.cmake
if(NOT ROOT)
  message(FATAL_ERROR "CheckLayers: set -DROOT=the source folder")
endif()

# Triples: the files a rule is for (a regular expression on the path from ROOT), the includes
# they may not name, and why.
# GL is renderer/gpu/'s alone; the core is every other folder of renderer/, found here rather than
# listed, so that a new folder is core until it is saved under gpu/.
set(gl_headers "epoxy/|EGL/|GL/|renderer/gpu/")
file(GLOB renderer_entries RELATIVE "${ROOT}/renderer" "${ROOT}/renderer/*")
set(core_folders "")
foreach(entry ${renderer_entries})
  if(IS_DIRECTORY "${ROOT}/renderer/${entry}" AND NOT entry STREQUAL "gpu")
    list(APPEND core_folders "${entry}")
  endif()
endforeach()
string(REPLACE ";" "|" core_folders "${core_folders}")
set(core_files "^renderer/(${core_folders})/")
set(rules
  "^renderer/" "^(imgui|GLFW/|ui/|app/)"
  "renderer/ has no ImGui or GLFW and knows nothing of ui/ or app/"
  "${core_files}" "^(${gl_headers})"
  "the GL-free core (tfs_core) includes no GL header"
  "^renderer/tf/" "^renderer/(render|formats)/"
  "tf/ depends on neither render/ nor formats/"
  "^ui/" "^(${gl_headers}|GLFW/|app/)"
  "ui/ edits models: no GL, no window system, nothing of app/")

file(GLOB_RECURSE sources RELATIVE "${ROOT}" "${ROOT}/renderer/*.h" "${ROOT}/renderer/*.cpp"
  "${ROOT}/ui/*.h" "${ROOT}/ui/*.cpp")
set(problems "")
foreach(file ${sources})
  file(STRINGS "${ROOT}/${file}" lines REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"]")
  list(LENGTH rules n)
  math(EXPR last "${n} - 1")
  foreach(i RANGE 0 ${last} 3)
    math(EXPR j "${i} + 1")
    math(EXPR k "${i} + 2")
    list(GET rules ${i} files)
    list(GET rules ${j} forbidden)
    list(GET rules ${k} why)
    if(NOT file MATCHES "${files}")
      continue()
    endif()
    foreach(line ${lines})
      string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*[<\"]([^>\"]+)[>\"].*" "\\1" included "${line}")
      if(included MATCHES "${forbidden}")
        string(APPEND problems "\n  ${file}: #include ${included}: ${why}")
      endif()
    endforeach()
  endforeach()
endforeach()
if(problems)
  message(FATAL_ERROR "An include crosses a layer (docs/architecture.md):${problems}")
endif()
