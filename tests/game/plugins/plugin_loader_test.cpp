// The plugin loader's checks on files that are not plugins, or plugins of
// another build, without loading anything (tests/e2e/plugin_test.sh loads a
// real one built against the installed package).
#include "game/plugins/plugin_loader.h"

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>

namespace spatial::plugin {
namespace {

std::filesystem::path temp_file(const std::string& name, const std::string& bytes) {
  const auto path = std::filesystem::temp_directory_path() / ("spatial_plugin_test_" + name);
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

PluginAbi this_build_record() {
  PluginAbi r{};
  std::memcpy(r.magic, SPATIAL_PLUGIN_MAGIC, sizeof(SPATIAL_PLUGIN_MAGIC));
  r.abi_version = SPATIAL_PLUGIN_ABI_VERSION;
  r.record_size = sizeof(PluginAbi);
  std::strncpy(r.fingerprint, SPATIAL_PLUGIN_FINGERPRINT, sizeof(r.fingerprint) - 1);
  std::strncpy(r.compiler, SPATIAL_PLUGIN_COMPILER, sizeof(r.compiler) - 1);
  return r;
}

TEST(PluginLoader, FilesThatAreNoPluginsAreRefusedByNameWithoutLoading) {
  auto missing = read_plugin_record("/nonexistent/dir/tool.so");
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().message, "/nonexistent/dir/tool.so: cannot be read");
  const auto text = temp_file("text.so", "this is not a library\n");
  auto not_elf = read_plugin_record(text);
  ASSERT_FALSE(not_elf);
  EXPECT_NE(not_elf.error().message.find("not a shared library (no ELF header)"), std::string::npos);
  const auto cut = temp_file("cut.so", std::string("\x7f" "ELF\x02\x01\x01", 7));  // an ELF header cut short
  EXPECT_FALSE(read_plugin_record(cut));
  // A real shared library without the record: this test's own C library.
  for (const char* libc : {"/lib/x86_64-linux-gnu/libc.so.6", "/usr/lib/x86_64-linux-gnu/libc.so.6"}) {
    if (!std::filesystem::exists(libc)) continue;
    auto foreign = read_plugin_record(libc);
    ASSERT_FALSE(foreign);
    EXPECT_NE(foreign.error().message.find("not a Spatial Sketch plugin"), std::string::npos) << foreign.error().message;
    auto loaded = load_plugin(libc);  // refused before dlopen: nothing of it runs
    ASSERT_FALSE(loaded);
    EXPECT_EQ(brief_refusal(libc, loaded.error().message), "libc.so.6: not a plugin");
    break;
  }
  std::filesystem::remove(text);
  std::filesystem::remove(cut);
}

TEST(PluginLoader, ARecordOfAnotherBuildIsNamedWhatDiffers) {
  PluginAbi record = this_build_record();
  EXPECT_EQ(record_mismatch(record), "");
  PluginAbi older = record;
  older.abi_version = SPATIAL_PLUGIN_ABI_VERSION + 1;
  EXPECT_NE(record_mismatch(older).find("built for plugin ABI " + std::to_string(SPATIAL_PLUGIN_ABI_VERSION + 1)),
            std::string::npos);
  PluginAbi other = record;
  other.fingerprint[0] = other.fingerprint[0] == '0' ? '1' : '0';
  const std::string why = record_mismatch(other);
  EXPECT_NE(why.find("built against other headers"), std::string::npos) << why;
  EXPECT_NE(why.find(SPATIAL_PLUGIN_FINGERPRINT), std::string::npos);  // both builds named
  EXPECT_EQ(brief_refusal("/x/circle_tool.so", "/x/circle_tool.so (plugin circle 1.0) refused: " + why),
            "circle_tool.so: built for another build: rebuild it");
  PluginAbi clang = record;  // the same headers, another compiler
  std::strncpy(clang.compiler, "clang-14-cxx11abi1", sizeof(clang.compiler) - 1);
  const std::string compiler_why = record_mismatch(clang);
  EXPECT_NE(compiler_why.find("built with another compiler or C++ library ABI (clang-14-cxx11abi1"), std::string::npos)
      << compiler_why;
  EXPECT_EQ(brief_refusal("c.so", compiler_why), "c.so: built with another compiler: rebuild it");
  PluginAbi resized = record;
  resized.record_size = 12;
  EXPECT_NE(record_mismatch(resized).find("its record is 12 bytes"), std::string::npos);
}

TEST(PluginLoader, TheFolderListsOnlySharedLibrariesInOrderAndMayBeAbsent) {
  const auto dir = std::filesystem::temp_directory_path() / "spatial_plugin_test_folder";
  std::filesystem::remove_all(dir);
  EXPECT_TRUE(plugins_in_folder(dir).empty());
  std::filesystem::create_directories(dir);
  for (const char* name : {"b.so", "a.so", "notes.txt"}) std::ofstream(dir / name) << "x";
  const auto files = plugins_in_folder(dir);
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(files[0].filename(), "a.so");
  EXPECT_EQ(files[1].filename(), "b.so");
  // Loading them refuses both (not libraries) and says so, once each, never failing the caller.
  setenv("SPATIAL_SKETCH_PLUGIN_DIR", dir.c_str(), 1);
  const PluginReport report = load_plugins({dir / "a.so"});  // named on the line too: loaded once
  unsetenv("SPATIAL_SKETCH_PLUGIN_DIR");
  EXPECT_TRUE(report.loaded.empty());
  ASSERT_EQ(report.refused.size(), 2u);
  ASSERT_EQ(report.refused_briefly.size(), 2u);
  EXPECT_EQ(report.refused_briefly[0], "a.so: not a plugin");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace spatial::plugin
