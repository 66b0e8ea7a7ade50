# The dependency table of docs/architecture.md (check_layering.cmake) on the real tree, every
# module present, and each rule's planted-violation twin, which must fail with that rule's message.
set(layering_check ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_layering.cmake)
add_test(NAME layering_dependency_table
         COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_SOURCE_DIR} "-DREQUIRE=core,fe,mol,io,render,haptics" -P ${layering_check})
set_tests_properties(layering_dependency_table PROPERTIES LABELS unit)

set(twins ${CMAKE_CURRENT_SOURCE_DIR}/scripts/layering_twins)
# twin tree :: the message its check must print
set(layering_twins
  "core_is_the_base :: layering: core_is_the_base violated: src/core/bad.cpp:2: #include \"tessera/fe/model/model.hpp\""
  "fe_without_mol :: layering: fe_without_mol violated: src/fe/bad.cpp:2: #include \"tessera/mol/structure/molecule.hpp\""
  "mol_without_fe :: layering: mol_without_fe violated: include/tessera/mol/bad.hpp:2: #include \"tessera/fe/model/model.hpp\""
  "fe_mol_below_io :: layering: fe_mol_below_io violated: src/mol/bad.cpp:2: #include \"tessera/io/input_file.hpp\""
  "algorithms_no_gl_ui :: layering: algorithms_no_gl_ui violated: src/io/bad.cpp:2: #include <GLFW/glfw3.h>"
  "dti_haptics_no_app_render :: layering: dti_haptics_no_app_render violated: src/dti/bad.cpp:2: #include \"tessera/render/renderer.hpp\""
  "dti_haptics_no_app_render :: layering: dti_haptics_no_app_render violated: include/tessera/haptics/bad.hpp:2: #include \"tessera/app/workbench.hpp\""
  "render_no_data :: layering: render_no_data violated: src/render/bad.cpp:2: #include \"tessera/mol/structure/molecule.hpp\""
  "render_no_ui :: layering: render_no_ui violated: include/tessera/render/bad.hpp:2: #include <imgui.h>"
  "no_parent_includes :: layering: no_parent_includes violated: src/fe/bad.cpp:2: #include \"../mol/structure/molecule.hpp\""
  "no_files :: layering: no files found under ROOT="
)
set(i 0)
foreach(twin ${layering_twins})
  string(REPLACE " :: " ";" parts "${twin}")
  list(GET parts 0 tree)
  list(GET parts 1 expect)
  math(EXPR i "${i} + 1")
  add_test(NAME layering_twin_${i}_${tree}
           COMMAND ${CMAKE_COMMAND} -DTWIN=${twins}/${tree} -DCHECK=${layering_check} "-DEXPECT=${expect}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/scripts/layering_twin.cmake)
  set_tests_properties(layering_twin_${i}_${tree} PROPERTIES LABELS unit)
endforeach()
add_test(NAME layering_twin_missing_module
         COMMAND ${CMAKE_COMMAND} -DTWIN=${twins}/missing_module -DCHECK=${layering_check} -DREQUIRE=core
                 "-DEXPECT=layering: module core has no files" -P ${CMAKE_CURRENT_SOURCE_DIR}/scripts/layering_twin.cmake)
set_tests_properties(layering_twin_missing_module PROPERTIES LABELS unit)
