# Fails when a file of an algorithm library (core, io, fe, mol) includes GL, EGL, GLFW or ImGui
# headers: algorithms must run without a display and be testable without a GL context.
file(GLOB_RECURSE files ${ROOT}/src/core/* ${ROOT}/src/io/* ${ROOT}/src/fe/* ${ROOT}/src/mol/*
                        ${ROOT}/include/tessera/core/* ${ROOT}/include/tessera/io/* ${ROOT}/include/tessera/fe/* ${ROOT}/include/tessera/mol/*)
set(bad "")
foreach(f ${files})
  file(STRINGS ${f} lines REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"](GL/|GLES|EGL/|GLFW/|glad/|imgui|KHR/|epoxy/|tessera/render/|tessera/app/)")
  if(lines)
    list(APPEND bad "${f}: ${lines}")
  endif()
endforeach()
if(bad)
  string(REPLACE ";" "\n" msg "${bad}")
  message(FATAL_ERROR "algorithm libraries include GL/windowing/UI headers:\n${msg}")
endif()
list(LENGTH files n)
message(STATUS "layering: ${n} files of core/io/fe/mol checked, none include GL, EGL, GLFW or ImGui")
