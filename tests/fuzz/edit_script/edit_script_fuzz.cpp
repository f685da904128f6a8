// libFuzzer target for edit scripts (`spatial-sketch edit --commands FILE`):
// any bytes must be refused with a message naming the step, or run step by
// step on a fresh document, never crash, hang or reach undefined behaviour;
// after each step the document must still serialise and undo must be safe.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "game/document/edit_script.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace spatial;
  auto script = document::parse_edit_script(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz");
  if (!script) return 0;
  ecs::Registry registry;
  document::Document doc(registry);
  document::Editor editor(doc);
  for (const nlohmann::json& step : *script) {
    if (!document::run_edit_step(editor, step)) continue;
    (void)doc.hash();
  }
  while (editor.history().can_undo())
    if (!editor.undo()) __builtin_trap();  // undo of what was done never fails
  if (doc.size() != 0) __builtin_trap();   // and gets back to the empty document
  return 0;
}
