#pragma once
// What makes a shared library a Spatial Sketch plugin, for plugin authors.
//
// A plugin is a shared library (built against the installed package:
// find_package(SpatialSketch), spatial_sketch_add_plugin(); examples/) whose
// tools register themselves exactly as the tools in the tree do
// (SPATIAL_REGISTER_TOOL, SPATIAL_REGISTER_PEN_TOOL, SPATIAL_REGISTER_PREVIEW,
// SPATIAL_REGISTER_OUTBOX), plus one line that names it:
//
//   SPATIAL_PLUGIN("circle", "1.0")
//
// That line puts a PluginAbi record in the library's ".spatial_plugin" ELF
// section. The application reads the record from the file before it loads
// the library (game/plugins/plugin_loader.h), so no code of a mismatched
// plugin ever runs: it is refused, with a message naming the file and what
// differs, and the application goes on without it.
//
// The record holds the ABI version (bumped by hand on a change the headers
// cannot show), the build's fingerprint (a hash of every engine and game
// header, generated when the application is built and installed with its
// headers) and the compiler the plugin was compiled with (its name, major
// version and libstdc++'s string ABI, taken by the preprocessor in the
// plugin's own translation unit). A plugin loads only into the build whose
// headers it was compiled against, made by the same compiler. Build options
// (-D flags) that change layouts without changing a header are not seen.
#include <cstdint>

#include "spatial/plugin_fingerprint.h"  // generated: SPATIAL_PLUGIN_FINGERPRINT

#define SPATIAL_PLUGIN_ABI_VERSION 1u

#define SPATIAL_PLUGIN_STR_INNER(x) #x
#define SPATIAL_PLUGIN_STR(x) SPATIAL_PLUGIN_STR_INNER(x)
#if defined(__clang__)
#define SPATIAL_PLUGIN_COMPILER_NAME "clang-" SPATIAL_PLUGIN_STR(__clang_major__)
#elif defined(__GNUC__)
#define SPATIAL_PLUGIN_COMPILER_NAME "gcc-" SPATIAL_PLUGIN_STR(__GNUC__)
#else
#define SPATIAL_PLUGIN_COMPILER_NAME "unknown"
#endif
#if defined(_GLIBCXX_USE_CXX11_ABI)
#define SPATIAL_PLUGIN_COMPILER SPATIAL_PLUGIN_COMPILER_NAME "-cxx11abi" SPATIAL_PLUGIN_STR(_GLIBCXX_USE_CXX11_ABI)
#else
#define SPATIAL_PLUGIN_COMPILER SPATIAL_PLUGIN_COMPILER_NAME
#endif
#define SPATIAL_PLUGIN_MAGIC "SPATIAL-PLUGIN"
#define SPATIAL_PLUGIN_SECTION ".spatial_plugin"

namespace spatial::plugin {

// Plain, fixed-size data, read from the file as bytes.
struct PluginAbi {
  char magic[16];                // SPATIAL_PLUGIN_MAGIC
  std::uint32_t abi_version;     // SPATIAL_PLUGIN_ABI_VERSION
  std::uint32_t record_size;     // sizeof(PluginAbi)
  char fingerprint[96];          // SPATIAL_PLUGIN_FINGERPRINT
  char compiler[32];             // SPATIAL_PLUGIN_COMPILER, as the plugin's compiler sees it
  char name[48];                 // the plugin's name
  char version[24];              // its own version
};

}  // namespace spatial::plugin

#define SPATIAL_PLUGIN(name, version)                                                                   \
  extern "C" __attribute__((used, section(SPATIAL_PLUGIN_SECTION), visibility("default")))             \
  const ::spatial::plugin::PluginAbi spatial_plugin_abi = {SPATIAL_PLUGIN_MAGIC, SPATIAL_PLUGIN_ABI_VERSION, \
                                                           sizeof(::spatial::plugin::PluginAbi),         \
                                                           SPATIAL_PLUGIN_FINGERPRINT, SPATIAL_PLUGIN_COMPILER,  \
                                                           name, version};
