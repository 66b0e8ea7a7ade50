# Embeds every shaders/<domain>/<name>.<stage>.glsl into the binary so tessera runs from anywhere;
# TESSERA_SHADER_DIR overrides them at run time (for shader work and for the broken-shader test).
file(GLOB_RECURSE shader_files CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*.glsl)
set(out ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
set(abs_files)
foreach(f ${shader_files})
  list(APPEND abs_files ${CMAKE_CURRENT_SOURCE_DIR}/${f})
endforeach()
string(REPLACE ";" "|" shader_files_arg "${shader_files}")
add_custom_command(OUTPUT ${out}
  COMMAND ${CMAKE_COMMAND} -DOUT=${out} -DROOT=${CMAKE_CURRENT_SOURCE_DIR} "-DFILES=${shader_files_arg}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  DEPENDS ${abs_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  COMMENT "Embedding shaders" VERBATIM)
add_library(tessera_shaders STATIC ${out})
target_compile_definitions(tessera_shaders PUBLIC TESSERA_SHADER_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
