#pragma once
// Commands and the editor. Every change to the document goes through a
// command: a stable string id ("stroke.draw"), parameters, and a function
// that changes the document through a Transaction (which records the delta
// for undo). A command's parameters are a typed struct (command_params.h):
// the JSON it is called with (by tools, edit scripts, the history) is decoded
// and checked before it runs, with refusals that name the field, and the
// struct's field list is its schema (`spatial-sketch commands`). Commands
// register themselves (SPATIAL_REGISTER_TYPED_COMMAND) from the module that
// owns them; game/document/builtin_commands.cpp holds the document's own.
//
//   Editor editor(doc);
//   editor.execute("layer.create", {{"name", "body"}});
//   editor.execute("curve.move_point", {{"curve", 12}, {"index", 2}, {"position", {1, 2, 3}}}, "drag-7");
//   editor.undo();
//
// Mirror twins (document::MirrorTwin) are kept by the editor, whoever calls
// it (the workbench's Session, `spatial-sketch edit`, tests): after a command
// runs, in the same transaction and so the same undo step,
//   - every object it changed whose linked twin it did not change has the
//     twin rewritten as its mirror image about the link's plane
//     (object.mirror_update);
//   - the twin of every object it erased is erased too (refused, with the
//     whole command, on a locked layer);
//   - when it erased a linked object, what it created (the pieces the eraser
//     leaves) gets linked twins in its place, about the erased link's plane;
//   - with mirror drawing (execute's mirror_plane), everything it created
//     gets a linked twin about that plane (object.mirror).
// object.unlink_mirror ends a link.
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "engine/core/static_registry.h"
#include "game/document/command_params.h"
#include "game/document/document.h"
#include "game/document/history.h"

namespace spatial::document {

struct CommandContext {
  Document& doc;    // read freely
  Transaction& tx;  // change only through this
  const nlohmann::json& params;
  std::vector<ObjectId> created;  // ids the command made (returned to the caller)
};

struct CommandInfo {
  std::string_view id;
  std::string_view summary;
  Status (*run)(CommandContext&);
  // The JSON Schema of its parameters (command_params.h), for commands
  // registered with SPATIAL_REGISTER_TYPED_COMMAND; null for one that reads
  // its JSON itself.
  nlohmann::json (*schema)() = nullptr;
};
using CommandRegistry = core::StaticRegistry<CommandInfo>;
const CommandInfo* find_command(std::string_view id);

// A typed command's entry: decodes ctx.params into P, then runs F on it.
template <class P, Status (*F)(CommandContext&, const P&)>
Status run_typed(CommandContext& ctx) {
  auto p = param::decode_params<P>(ctx.params);
  if (!p) return p.error();
  return F(ctx, *p);
}

// Appends every executed command to a journal (see journal.h).
class CommandObserver {
 public:
  virtual ~CommandObserver() = default;
  virtual void executed(const HistoryNode& node, bool merged) = 0;
  virtual void moved(NodeId current) = 0;  // undo, redo, checkout
  virtual void named(NodeId node, const std::string& name) = 0;
};

class Editor {
 public:
  explicit Editor(Document& doc) : doc_(doc) {}
  Editor(Document& doc, History history) : doc_(doc), history_(std::move(history)) {}

  struct Executed {
    NodeId node = 0;
    std::vector<ObjectId> created;  // the command's, then the twins made for them
    std::vector<ObjectId> changed;  // every object this command touched (created, changed or erased), twins too
  };
  // Runs a command, then keeps mirror twins (above). On failure nothing is
  // changed (the partial delta is rolled back) and the error says why.
  // Commands of the same id with the same non-empty merge_key in a row become
  // one undo step (History::record); the key is stored with this session's
  // prefix (merge_key_prefix()), so it never matches a key of another
  // session. mirror_plane ([nx, ny, nz, d], or null): mirror drawing, every
  // object the command creates gets a linked twin about it.
  Result<Executed> execute(std::string_view command, const nlohmann::json& params = nlohmann::json::object(),
                           std::string merge_key = {}, double time_s = 0.0,
                           const nlohmann::json& mirror_plane = nullptr);
  // "<this session's id block, hex>/": what execute() puts before a merge key.
  std::string merge_key_prefix();
  Status undo();
  Status redo(std::optional<NodeId> child = std::nullopt);
  Status checkout(NodeId node);
  // Names a history node (History::name's rules), journaled like a command.
  Status name(NodeId node, std::string name);

  Document& document() { return doc_; }
  History& history() { return history_; }
  const History& history() const { return history_; }
  void set_observer(CommandObserver* o) { observer_ = o; }
  bool modified() const { return modified_; }
  void mark_saved() { modified_ = false; }

 private:
  Document& doc_;
  History history_;
  CommandObserver* observer_ = nullptr;
  bool modified_ = false;
};

// The twin rule above, for a command that has just run in `tx` (Editor::execute
// calls it; it is here for commands that run others). `created` is the
// command's; the twins made are appended.
Status keep_mirror_twins(Document& doc, Transaction& tx, std::vector<ObjectId>& created,
                         const nlohmann::json& mirror_plane = nullptr);

}  // namespace spatial::document

#define SPATIAL_DOC_CONCAT_INNER(a, b) a##b
#define SPATIAL_DOC_CONCAT(a, b) SPATIAL_DOC_CONCAT_INNER(a, b)
#define SPATIAL_REGISTER_COMMAND(id, summary, fn)                                                                    \
  namespace {                                                                                                        \
  [[maybe_unused]] const bool SPATIAL_DOC_CONCAT(spatial_command_registered_,                                        \
                                                 __LINE__) = ::spatial::document::CommandRegistry::add({id, summary, \
                                                                                                        fn});        \
  }

// A command whose parameters are the struct `params_type` (command_params.h);
// fn is Status fn(CommandContext&, const params_type&).
#define SPATIAL_REGISTER_TYPED_COMMAND(id, summary, params_type, fn)                                           \
  namespace {                                                                                                  \
  [[maybe_unused]] const bool SPATIAL_DOC_CONCAT(spatial_command_registered_, __LINE__) =                      \
      ::spatial::document::CommandRegistry::add({id, summary, &::spatial::document::run_typed<params_type, fn>, \
                                                 &::spatial::document::param::params_schema<params_type>});    \
  }
