# engine/: the reusable engine. It knows nothing of cars or sketching.
spatial_module(engine_core
  SOURCES core/assert.cpp core/atomic_file.cpp core/json_text.cpp
  DEPS nlohmann_json::nlohmann_json)

spatial_module(engine_ecs
  SOURCES ecs/registry.cpp ecs/command_buffer.cpp
  DEPS engine_core)

spatial_module(engine_frame
  SOURCES frame/frame_graph.cpp frame/worker_pool.cpp
  DEPS engine_ecs Threads::Threads
  PRIVATE_DEPS nlohmann_json::nlohmann_json)

spatial_module(engine_cli
  SOURCES cli/program.cpp
  DEPS engine_core
  PRIVATE_DEPS CLI11::CLI11)


spatial_module(engine_geom
  SOURCES geom/basis.cpp geom/nurbs_curve.cpp geom/nurbs_surface.cpp geom/curve_edit.cpp geom/curve_query.cpp geom/fit.cpp
          geom/surface_construct.cpp geom/surface_grid.cpp geom/tessellate.cpp
          geom/subdivision_surface.cpp
  DEPS engine_core third_party::glm
  PRIVATE_DEPS Eigen3::Eigen third_party::opensubdiv)

# The kernel's subcommand (`spatial-sketch nurbs eval`), linked whole into the program.
spatial_module(engine_geom_cli
  SOURCES geom/cli/nurbs_command.cpp
  DEPS engine_geom engine_cli
  PRIVATE_DEPS CLI11::CLI11 nlohmann_json::nlohmann_json)

spatial_module(engine_input
  SOURCES input/trace.cpp input/sample_guard.cpp input/one_euro_filter.cpp input/dtrack.cpp input/nav_device.cpp
          input/hidapi_backend.cpp input/trace_replay.cpp input/desktop_pen.cpp input/tracker_source.cpp
  DEPS engine_core engine_frame third_party::glm
  PRIVATE_DEPS third_party::hidapi)

# engine/gpu: the only module that talks to Vulkan directly.
spatial_module(engine_gpu
  SOURCES gpu/offset_allocator.cpp gpu/retire_queue.cpp gpu/device_chooser.cpp gpu/memory.cpp gpu/device.cpp
          gpu/resources.cpp gpu/pipeline.cpp gpu/window.cpp
  DEPS engine_core Vulkan::Vulkan
  PRIVATE_DEPS glfw)

# engine/render: stereo projection, the render graph, draw lists and the scene renderer.
spatial_module(engine_render
  SOURCES render/stereo_projection.cpp render/stereo_output.cpp render/geometry_store.cpp render/drawables.cpp
          render/render_prep.cpp render/render_graph.cpp render/geom_drawables.cpp render/image_io.cpp render/scene_renderer.cpp
          render/window_presenter.cpp render/render_system.cpp
  DEPS engine_gpu engine_frame engine_input engine_geom third_party::glm
  PRIVATE_DEPS third_party::stb)
add_dependencies(engine_render spatial_shaders)
# Vulkan's idiom `VkFooCreateInfo info{VK_STRUCTURE_TYPE_...}` zero-initialises the rest on purpose.
target_compile_options(engine_gpu PRIVATE -Wno-missing-field-initializers)
target_compile_options(engine_render PRIVATE -Wno-missing-field-initializers)
