# Script mode: writes OUT, one GLSL source from FILES (joined by '|'): the first as it is (it
# holds #version), then each further file N after "#line 1 N", so that a compiler message "N:L"
# names line L of file N.
string(REPLACE "|" ";" FILES "${FILES}")
set(body "")
set(index 0)
foreach(f ${FILES})
  file(READ ${f} content)
  if(index GREATER 0)
    get_filename_component(name ${f} NAME)
    string(APPEND body "// ---- ${index}: ${name}\n#line 1 ${index}\n")
  endif()
  string(APPEND body "${content}")
  math(EXPR index "${index} + 1")
endforeach()
file(WRITE ${OUT}.tmp "${body}")
file(RENAME ${OUT}.tmp ${OUT})
