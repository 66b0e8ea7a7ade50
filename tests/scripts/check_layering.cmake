# The dependency table of docs/architecture.md, enforced on #include lines. Each rule: the modules
# it covers (src/<m>/ and include/tessera/<m>/; dti and haptics are checked as soon as they exist),
# the includes they must not use, and the message a violation prints:
#   layering: <rule> violated: <file>:<line>: <include>
# Fails when any rule is violated, when no file at all is found under ROOT (a wrong ROOT must not
# pass), and when a module named in REQUIRE (comma-separated) has no files. Every rule has a twin tree in
# tests/scripts/layering_twins/<rule>/ that must fail with that rule's message (layering.cmake).
if(NOT CMAKE_SCRIPT_MODE_FILE)
  return()  # tests/CMakeLists.txt includes every scripts/*.cmake; the check runs only with cmake -P
endif()
cmake_minimum_required(VERSION 3.16)  # IN_LIST
if(NOT DEFINED ROOT)
  message(FATAL_ERROR "layering: ROOT not given (cmake -DROOT=<source tree> -P check_layering.cmake)")
endif()

set(gl_ui "GL/|GLES|EGL/|GLFW/|glad/|imgui|KHR/|epoxy/")
# rule name :: modules (comma-separated) :: forbidden include prefix (regex) :: what the rule says
set(rules
  "core_is_the_base :: core :: tessera/(fe|mol|io|render|app|cli|dti|haptics)/ :: core includes none of fe, mol, io, render, app"
  "fe_without_mol :: fe :: tessera/mol/ :: fe never includes mol"
  "mol_without_fe :: mol :: tessera/fe/ :: mol never includes fe"
  "fe_mol_below_io :: fe,mol :: tessera/io/ :: fe and mol never include io (io reads files into them)"
  "algorithms_no_gl_ui :: core,io,fe,mol,dti,haptics :: (${gl_ui}|tessera/render/|tessera/app/|tessera/cli/) :: io and algorithm modules include no GL, windowing, UI, render or app headers"
  "dti_haptics_no_app_render :: dti,haptics :: tessera/(app|render|cli)/ :: dti and haptics include neither app nor render"
  "render_no_data :: render :: tessera/(fe|mol|io|dti|haptics|app|cli)/ :: render includes no fe, mol, io, dti, haptics or app headers"
  "render_no_ui :: render :: imgui :: render includes no ImGui (the app draws the UI)"
  "no_parent_includes :: core,io,fe,mol,render,dti,haptics :: \\.\\./ :: library files include by module path, never \"../\" (it would slip past these rules)"
)

set(total 0)
set(bad "")
set(seen_modules "")
foreach(rule ${rules})
  string(REPLACE " :: " ";" parts "${rule}")
  list(GET parts 0 name)
  list(GET parts 1 modules_csv)
  list(GET parts 2 forbidden)
  list(GET parts 3 says)
  string(REPLACE "," ";" modules "${modules_csv}")
  foreach(m ${modules})
    file(GLOB_RECURSE files ${ROOT}/src/${m}/* ${ROOT}/include/tessera/${m}/*)
    list(LENGTH files n)
    if(n GREATER 0 AND NOT m IN_LIST seen_modules)
      list(APPEND seen_modules ${m})
      math(EXPR total "${total} + ${n}")
    endif()
    foreach(f ${files})
      file(STRINGS ${f} lines REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"](${forbidden})")
      if(lines)
        file(READ ${f} content)
      endif()
      foreach(l ${lines})
        string(FIND "${content}" "${l}" pos)
        string(SUBSTRING "${content}" 0 ${pos} head)
        string(REGEX MATCHALL "\n" newlines "${head}")
        list(LENGTH newlines line)
        math(EXPR line "${line} + 1")
        file(RELATIVE_PATH rel ${ROOT} ${f})
        string(STRIP "${l}" l)
        list(APPEND bad "layering: ${name} violated: ${rel}:${line}: ${l}  (${says})")
      endforeach()
    endforeach()
  endforeach()
endforeach()

if(total EQUAL 0)
  message(FATAL_ERROR "layering: no files found under ROOT=${ROOT} (src/<module>/, include/tessera/<module>/): wrong ROOT?")
endif()
string(REPLACE "," ";" REQUIRE "${REQUIRE}")
foreach(m ${REQUIRE})
  if(NOT m IN_LIST seen_modules)
    message(FATAL_ERROR "layering: module ${m} has no files under ROOT=${ROOT}: wrong ROOT or a moved module?")
  endif()
endforeach()
if(bad)
  string(REPLACE ";" "\n" msg "${bad}")
  message(FATAL_ERROR "${msg}")
endif()
list(LENGTH rules rule_count)
message(STATUS "layering: ${total} files of ${seen_modules} checked against ${rule_count} rules, none violated")
