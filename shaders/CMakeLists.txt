# GLSL -> SPIR-V at build time, embedded as C++ arrays in generated headers
# (${CMAKE_BINARY_DIR}/generated/spatial/shaders/<name>.h, array spv_<name>);
# nothing compiled is committed. Every *.vert/*.frag here is compiled; vertex
# shaders twice: SPATIAL_MULTIVIEW=1 (both eyes in one pass, gl_ViewIndex)
# as <name>_mv and SPATIAL_MULTIVIEW=0 (one eye per pass, push constant) as <name>.
file(GLOB shader_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.vert ${CMAKE_CURRENT_SOURCE_DIR}/*.frag)
list(SORT shader_sources)
file(GLOB shader_includes CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.glsl)
set(SPATIAL_SHADER_HEADER_DIR ${CMAKE_BINARY_DIR}/generated/spatial/shaders)
set(shader_outputs)

function(spatial_compile_shader src variant_name defines)
  set(out ${SPATIAL_SHADER_HEADER_DIR}/${variant_name}.h)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${SPATIAL_SHADER_HEADER_DIR}
    COMMAND ${GLSLANG_VALIDATOR} -V --target-env vulkan1.3 -I${CMAKE_CURRENT_SOURCE_DIR} ${defines}
            --vn spv_${variant_name} -o ${out} ${src}
    DEPENDS ${src} ${shader_includes}
    COMMENT "glslangValidator ${variant_name}"
    VERBATIM)
  set(shader_outputs ${shader_outputs} ${out} PARENT_SCOPE)
endfunction()

foreach(src ${shader_sources})
  get_filename_component(stem ${src} NAME_WE)
  get_filename_component(ext ${src} LAST_EXT)
  string(SUBSTRING ${ext} 1 -1 stage)
  if(stage STREQUAL "vert")
    spatial_compile_shader(${src} ${stem}_vert_mv "-DSPATIAL_MULTIVIEW=1")
    spatial_compile_shader(${src} ${stem}_vert "-DSPATIAL_MULTIVIEW=0")
  else()
    spatial_compile_shader(${src} ${stem}_${stage} "")
  endif()
endforeach()
add_custom_target(spatial_shaders ALL DEPENDS ${shader_outputs})
