// libFuzzer target for journal recovery: any bytes in DOC.journal must give a
// recovery or an error naming the line, never a crash, a hang or undefined
// behaviour; and a recovered journal, resumed and recovered again, must give
// the same document.
//
// Byte 0 chooses how the rest is used: even, as the file is; odd, with every
// line's checksum recomputed first, so that mutations reach the JSON records
// and their replay rather than stopping at the checksum.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include "game/document/journal.h"

namespace {

std::string rechecksummed(const std::string& bytes) {
  std::string out;
  std::size_t pos = 0;
  while (pos < bytes.size()) {
    std::size_t end = bytes.find('\n', pos);
    const bool last = end == std::string::npos;
    if (last) end = bytes.size();
    std::string line = bytes.substr(pos, end - pos);
    const std::size_t tab = line.rfind('\t');
    if (tab != std::string::npos) line.resize(tab);
    out += line + "\t" + spatial::document::journal_line_checksum(line);
    if (!last) out += "\n";
    pos = end + 1;
  }
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  using namespace spatial;
  static const std::string path = "/tmp/spatial_journal_fuzz_" + std::to_string(::getpid()) + ".journal";
  std::string bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  if (data[0] & 1) bytes = rechecksummed(bytes);
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;

  ecs::Registry registry;
  document::Document doc(registry);
  document::History history;
  auto recovered = document::recover_journal(path, doc, history);
  if (!recovered) return 0;
  (void)doc.to_json().dump();
  const std::uint64_t hash = doc.hash();

  // Resume (cuts the torn tail), then recover onto a fresh document: the same.
  {
    auto journal = document::Journal::resume(path, *recovered);
    if (!journal) __builtin_trap();
  }
  ecs::Registry registry2;
  document::Document doc2(registry2);
  document::History history2;
  auto again = document::recover_journal(path, doc2, history2);
  if (!again || again->torn_tail || doc2.hash() != hash) __builtin_trap();
  return 0;
}
