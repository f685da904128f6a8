#include "game/plugins/plugin_loader.h"

#include <dlfcn.h>
#include <elf.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <set>

#include "game/core/tool_registry.h"
#include "game/workbench/pen_tools.h"
#include "game/workbench/workbench.h"

namespace spatial::plugin {
namespace {

std::string text_of(const char* field, std::size_t size) { return std::string(field, strnlen(field, size)); }

template <class T>
bool read_at(std::ifstream& in, std::uint64_t offset, T& out) {
  in.seekg(static_cast<std::streamoff>(offset));
  in.read(reinterpret_cast<char*>(&out), sizeof(T));
  return bool(in);
}

// The registries a plugin's tools add to, and how many entries each had before it.
struct RegistrySizes {
  std::size_t tools = game::ToolRegistry::entries().size();
  std::size_t pen_tools = workbench::PenToolRegistry::entries().size();
  std::size_t previews = workbench::PreviewRegistry::entries().size();
  std::size_t outboxes = workbench::OutboxRegistry::entries().size();
  void restore() const {
    game::ToolRegistry::truncate(tools);
    workbench::PenToolRegistry::truncate(pen_tools);
    workbench::PreviewRegistry::truncate(previews);
    workbench::OutboxRegistry::truncate(outboxes);
  }
};

// Names already taken in a registry's first `before` entries, and the first added after them that is taken.
template <class Registry, class Name>
std::string taken_name(std::size_t before, Name name, const char* what) {
  const auto& entries = Registry::entries();
  std::set<std::string_view> names;
  for (std::size_t i = 0; i < before && i < entries.size(); ++i) names.insert(name(entries[i]));
  for (std::size_t i = before; i < entries.size(); ++i)
    if (!names.insert(name(entries[i])).second)
      return std::string("its ") + what + " \"" + std::string(name(entries[i])) + "\" is already there";
  return {};
}

// What the entries added since `before` clash with: tool, outbox and preview
// names, pen tool ids and keys (only problems the plugin brought: the tree's own are the start's).
std::string clashes(const RegistrySizes& before, const std::vector<std::string>& problems_before) {
  if (auto why = taken_name<game::ToolRegistry>(before.tools, [](const auto& t) { return t.name; }, "tool");
      !why.empty())
    return why;
  if (auto why = taken_name<workbench::OutboxRegistry>(before.outboxes, [](const auto& o) { return o.name; }, "outbox");
      !why.empty())
    return why;
  if (auto why =
          taken_name<workbench::PreviewRegistry>(before.previews, [](const auto& p) { return p.name; }, "preview");
      !why.empty())
    return why;
  for (const std::string& problem : workbench::check_pen_tools())
    if (std::find(problems_before.begin(), problems_before.end(), problem) == problems_before.end()) return problem;
  return {};
}

}  // namespace

Result<PluginAbi> read_plugin_record(const std::filesystem::path& file) {
  const std::string where = file.string();
  std::ifstream in(file, std::ios::binary);
  if (!in) return make_error(where + ": cannot be read");
  Elf64_Ehdr header{};
  if (!read_at(in, 0, header) || std::memcmp(header.e_ident, ELFMAG, SELFMAG) != 0)
    return make_error(where + ": not a shared library (no ELF header)");
  if (header.e_ident[EI_CLASS] != ELFCLASS64 || header.e_ident[EI_DATA] != ELFDATA2LSB)
    return make_error(where + ": not a 64-bit little-endian library, as this machine's are");
  if (header.e_type != ET_DYN) return make_error(where + ": not a shared library (ELF type " +
                                                 std::to_string(header.e_type) + ")");
  if (header.e_shentsize != sizeof(Elf64_Shdr) || header.e_shnum == 0 || header.e_shstrndx >= header.e_shnum)
    return make_error(where + ": its ELF section table is malformed");
  Elf64_Shdr names{};
  if (!read_at(in, header.e_shoff + std::uint64_t(header.e_shstrndx) * sizeof(Elf64_Shdr), names))
    return make_error(where + ": its ELF section names cannot be read");
  for (std::uint16_t i = 0; i < header.e_shnum; ++i) {
    Elf64_Shdr section{};
    if (!read_at(in, header.e_shoff + std::uint64_t(i) * sizeof(Elf64_Shdr), section))
      return make_error(where + ": its ELF section table is cut short");
    if (section.sh_name >= names.sh_size) continue;
    char name[sizeof(SPATIAL_PLUGIN_SECTION) + 1] = {};
    in.seekg(static_cast<std::streamoff>(names.sh_offset + section.sh_name));
    in.read(name, sizeof(name) - 1);
    in.clear();
    if (std::strcmp(name, SPATIAL_PLUGIN_SECTION) != 0) continue;
    PluginAbi record{};
    if (section.sh_size < sizeof(PluginAbi) || !read_at(in, section.sh_offset, record) ||
        std::memcmp(record.magic, SPATIAL_PLUGIN_MAGIC, sizeof(SPATIAL_PLUGIN_MAGIC)) != 0)
      return make_error(where + ": its " SPATIAL_PLUGIN_SECTION " record is malformed");
    return record;
  }
  return make_error(where + ": not a Spatial Sketch plugin (no " SPATIAL_PLUGIN_SECTION
                    " record: a plugin says SPATIAL_PLUGIN(name, version), game/plugins/plugin_abi.h)");
}

std::string record_mismatch(const PluginAbi& record) {
  if (record.abi_version != SPATIAL_PLUGIN_ABI_VERSION)
    return "it was built for plugin ABI " + std::to_string(record.abi_version) + ", this application has " +
           std::to_string(SPATIAL_PLUGIN_ABI_VERSION);
  if (record.record_size != sizeof(PluginAbi)) return "its record is " + std::to_string(record.record_size) +
                                                      " bytes, this application's " + std::to_string(sizeof(PluginAbi));
  const std::string their_compiler = text_of(record.compiler, sizeof(record.compiler));
  if (their_compiler != SPATIAL_PLUGIN_COMPILER)
    return "it was built with another compiler or C++ library ABI (" + their_compiler + ", this application " +
           SPATIAL_PLUGIN_COMPILER + "): rebuild it with the application's compiler";
  const std::string theirs = text_of(record.fingerprint, sizeof(record.fingerprint));
  if (theirs != SPATIAL_PLUGIN_FINGERPRINT)
    return "it was built against other headers (its build " + theirs + ", this application's " +
           SPATIAL_PLUGIN_FINGERPRINT + "): rebuild it against this installation";
  return {};
}

Result<LoadedPlugin> load_plugin(const std::filesystem::path& file) {
  auto record = read_plugin_record(file);
  if (!record) return record.error();
  LoadedPlugin plugin{file, text_of(record->name, sizeof(record->name)),
                      text_of(record->version, sizeof(record->version)), {}, {}};
  const std::string who = file.string() + " (plugin " + plugin.name + " " + plugin.version + ")";
  if (const std::string why = record_mismatch(*record); !why.empty()) return make_error(who + " refused: " + why);
  const RegistrySizes before;
  const std::vector<std::string> problems_before = workbench::check_pen_tools();
  void* handle = dlopen(std::filesystem::absolute(file).c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    before.restore();
    const char* why = dlerror();
    return make_error(who + " cannot be loaded: " + (why ? why : "the dynamic loader gives no reason"));
  }
  if (const std::string why = clashes(before, problems_before); !why.empty()) {
    before.restore();  // the library stays mapped: its registrations are gone, so none of its code is called
    return make_error(who + " refused: " + why);
  }
  const auto& tools = game::ToolRegistry::entries();
  for (std::size_t i = before.tools; i < tools.size(); ++i) plugin.tools.emplace_back(tools[i].name);
  const auto& pens = workbench::PenToolRegistry::entries();
  for (std::size_t i = before.pen_tools; i < pens.size(); ++i) plugin.pen_tools.emplace_back(pens[i].id);
  if (plugin.tools.empty()) {
    before.restore();  // its previews, outboxes and pen tools would run with no system of its own
    return make_error(who + " registers no tool (SPATIAL_REGISTER_TOOL): nothing to use");
  }
  return plugin;
}

std::vector<std::filesystem::path> plugins_in_folder(const std::filesystem::path& folder) {
  std::vector<std::filesystem::path> files;
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) return files;
  for (const auto& entry : std::filesystem::directory_iterator(folder, ec))
    if (entry.path().extension() == ".so" && entry.is_regular_file(ec)) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

std::filesystem::path default_plugin_folder() {
  if (const char* dir = std::getenv("SPATIAL_SKETCH_PLUGIN_DIR"); dir && *dir) return dir;
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  return exe.parent_path().parent_path() / "lib" / "spatial-sketch" / "plugins";
}

std::string brief_refusal(const std::filesystem::path& file, const std::string& message) {
  static const std::pair<const char*, const char*> kReasons[] = {
      {"cannot be read", "cannot be read"},
      {"not a Spatial Sketch plugin", "not a plugin"},
      {"built for plugin ABI", "built for another version: rebuild it"},
      {"built against other headers", "built for another build: rebuild it"},
      {"built with another compiler", "built with another compiler: rebuild it"},
      {"its record is", "built for another version: rebuild it"},
      {"cannot be loaded", "cannot be loaded (see the log)"},
      {"already there", "its tool is already there"},
      {"both claim the key", "its key is taken"},
      {"two pen tools have the id", "its tool is already there"},
      {"registers no tool", "has no tool"},
      {"record is malformed", "damaged"},
      {"not a shared library", "not a plugin"},
      {"little-endian library", "not for this machine"},
      {"ELF section", "damaged"},
  };
  for (const auto& [phrase, brief] : kReasons)
    if (message.find(phrase) != std::string::npos) return file.filename().string() + ": " + brief;
  return file.filename().string() + ": refused (see the log)";
}

PluginReport load_plugins(const std::vector<std::filesystem::path>& files, bool use_folder) {
  PluginReport report;
  std::vector<std::filesystem::path> all;
  if (use_folder) all = plugins_in_folder(default_plugin_folder());
  all.insert(all.end(), files.begin(), files.end());
  std::set<std::filesystem::path> seen;
  for (const auto& file : all) {
    std::error_code ec;
    const auto canonical = std::filesystem::weakly_canonical(file, ec);
    if (!seen.insert(ec ? file : canonical).second) continue;  // named twice, or in the folder and on the line
    auto loaded = load_plugin(file);
    if (loaded)
      report.loaded.push_back(std::move(*loaded));
    else {
      report.refused.push_back(loaded.error().message);
      report.refused_briefly.push_back(brief_refusal(file, loaded.error().message));
    }
  }
  return report;
}

}  // namespace spatial::plugin
