// libFuzzer target for the document loader: any bytes must give a document,
// a report or an error, never a crash, a hang or undefined behaviour.
// Built with clang 14 (-fsanitize=fuzzer,address,undefined) and run briefly by
// ctest from the seed corpus in tests/fuzz/corpus/document_loader.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "game/document/document_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  spatial::ecs::Registry registry;
  spatial::document::Document doc(registry);
  spatial::document::History history;
  auto report = spatial::document::load_document_text(std::string_view(reinterpret_cast<const char*>(data), size),
                                                      "fuzz", doc, history);
  if (report) {
    // Whatever loaded must serialise, and undo/redo must stay safe.
    (void)doc.to_json().dump();
    for (int k = 0; k < 3 && history.can_undo(); ++k) (void)history.undo(doc);
    (void)doc.hash();
  }
  return 0;
}
