# GLSL -> SPIR-V at build time, into ${CMAKE_BINARY_DIR}/shaders/<name>.spv.
# Never committed. Every *.vert/*.frag/*.geom/*.comp here is compiled.
file(GLOB shader_sources CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.vert ${CMAKE_CURRENT_SOURCE_DIR}/*.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/*.geom ${CMAKE_CURRENT_SOURCE_DIR}/*.comp)
list(SORT shader_sources)
set(SPATIAL_SHADER_DIR ${CMAKE_BINARY_DIR}/shaders CACHE INTERNAL "Where compiled SPIR-V goes")
file(GLOB shader_includes CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.glsl)
set(spirv_outputs)
foreach(src ${shader_sources})
  get_filename_component(file_name ${src} NAME)
  set(out ${SPATIAL_SHADER_DIR}/${file_name}.spv)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${SPATIAL_SHADER_DIR}
    COMMAND ${GLSLANG_VALIDATOR} -V --target-env vulkan1.3 -I${CMAKE_CURRENT_SOURCE_DIR} -o ${out} ${src}
    DEPENDS ${src} ${shader_includes}
    COMMENT "glslangValidator ${file_name}"
    VERBATIM)
  list(APPEND spirv_outputs ${out})
endforeach()
add_custom_target(spatial_shaders ALL DEPENDS ${spirv_outputs})
