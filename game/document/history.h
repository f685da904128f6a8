#pragma once
// Unlimited undo/redo as a tree. Every command's effect is recorded as a
// delta (each touched object's JSON before and after; the settings likewise),
// so undo and redo never re-run a command and cannot drift. A new command
// after an undo starts a branch; old branches stay reachable (checkout) and
// can be named as design alternatives ("version B").
//
// Alternatives (what the designer steps between with [ and ], the menu, the
// HUD and `spatial-sketch history`): the alternatives are the branch tips,
// each a complete version of the design. Every node belongs to exactly one
// alternative's own line: the one reached by following first children
// (children[0], the oldest) down to a tip. So
//   - alternatives are numbered in the order they were started (by the id of
//     the first node of their own line): drawing on one never renumbers it,
//     and a new branch is always the last;
//   - an alternative's name is the newest name on its own line, so naming a
//     step and drawing on keeps the name; its display name is that name, or
//     "alternative K" (1-based in that order);
//   - the alternative the designer is on is the one redo leads to from the
//     current node (redo follows the most recent child), `steps_back` redos
//     short of its tip;
//   - stepping to the next / previous alternative checks out its tip, and
//     wraps around at either end.
//
// Compacting (compacted() below; `spatial-sketch history DOC --compact`), so a
// long history does not swamp the file: the root (node 0) stays the empty
// document in every history, compacted or not, so every file loads with the
// same loader and the whole history stays undoable to empty. What compacting
// drops:
//   - before:NODE: the steps from the root to NODE (NODE included) become one
//     step, node 1, "history.compacted" (params {"steps": how many it stands
//     for}), whose delta creates the objects as they were at NODE (and sets
//     NODE's settings); it keeps NODE's name. NODE's descendants follow it
//     unchanged; every branch that does not pass through NODE is dropped.
//     Undoing step 1 empties the document: it is the only step left between
//     the empty document and NODE's state. When NODE is already a first step
//     (its parent is the root) it is kept as it is, with its own command.
//   - branches: only the path from the root to the tip of the alternative the
//     current step is on (where redo leads) is kept, every step of it.
//   - all: before the current step, and its redo steps dropped too: one step
//     (or none, at the root) that is the document as it is.
// The current step must survive (a request that would drop it is refused and
// changes nothing); names on surviving steps stay, the others go with their
// steps. The nodes left are renumbered 1..n in their old order (a node's id is
// its index), so their children keep their order and redo leads where it led.
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "engine/core/result.h"
#include "game/document/document.h"
#include "game/document/object_state.h"

namespace spatial::document {

struct ObjectChange {
  ObjectId id = 0;
  ObjectState before, after;  // null: the object does not exist
};

struct Delta {
  std::vector<ObjectChange> objects;
  nlohmann::json settings_before, settings_after;  // null: unchanged
  bool empty() const { return objects.empty() && settings_before.is_null(); }
};

// Records a command's changes to the document as it makes them.
class Transaction {
 public:
  explicit Transaction(Document& doc) : doc_(doc) {}
  Document& document() { return doc_; }
  Status put(const nlohmann::json& object);
  // Edits component C of object `id` in place (Document::patch: the entity
  // stays, the view redraws that object only), recorded like put(). The
  // error names the object when it does not exist or has no C.
  template <class C, class F>
  Status patch(ObjectId id, F&& edit) {
    if (!doc_.contains(id)) return make_error("no object " + std::to_string(id));
    if (!doc_.registry().has<C>(doc_.entity(id)))
      return make_error("object " + std::to_string(id) + " has no " + std::string(C::kTypeName));
    ObjectChange& c = change_for(id);
    doc_.patch<C>(id, std::forward<F>(edit));
    c.after = doc_.state(id);
    return {};
  }
  // Edits any of object `id`'s components in place (Document::patch_entity), recorded like put().
  template <class F>
  Status patch_entity(ObjectId id, F&& edit) {
    if (!doc_.contains(id)) return make_error("no object " + std::to_string(id));
    ObjectChange& c = change_for(id);
    doc_.patch_entity(id, std::forward<F>(edit));
    c.after = doc_.state(id);
    return {};
  }
  void erase(ObjectId id);
  Status set_settings(const nlohmann::json& settings);
  // What was recorded so far (an object written back unchanged has before == after).
  const Delta& delta() const { return delta_; }
  Delta take();

 private:
  ObjectChange& change_for(ObjectId id);
  Document& doc_;
  Delta delta_;
};

// Applies a delta forward (after states) or backward (before states).
Status apply_delta(Document& doc, const Delta& delta, bool forward);

// A history node's id is its index in its history: 0 the root (the empty
// document), then 1, 2, ... in the order the nodes were recorded. It is
// unique within one document's history (its file and its journal, which
// continues the numbering) and is what the designer types ("history
// --checkout 12"); it is not unique across documents or copies of one. What
// a node changed refers to objects by ObjectId, which is unique across
// sessions and sites (document.h), so merging two histories would renumber
// their nodes only, never the objects.
using NodeId = std::uint64_t;

struct Alternative {
  NodeId tip = 0;
  NodeId start = 0;  // the first node of its own line (orders the alternatives)
  std::string name;  // the newest given name on its own line, or empty
};

struct AlternativePosition {
  std::size_t index = 0;       // into alternatives()
  std::size_t count = 0;       // how many there are (0: an empty history)
  std::size_t steps_back = 0;  // redos from the current node to that alternative's tip
};

// What is wrong with a name for a history node, or "" when it is fine: not
// empty or only spaces, not only digits (it would read as a node number), at
// most 64 characters, no control characters.
std::string history_name_problem(std::string_view name);

struct HistoryNode {
  NodeId id = 0, parent = 0;
  std::string command;  // stable command id, e.g. "stroke.draw"
  StoredJson params;    // as the command was given them (a database's are read when first used)
  Delta delta;
  std::vector<NodeId> children;  // in creation order
  std::string name;              // a design alternative's name, if given
  std::string merge_key;         // continuous edits with the same key merge (see History::record)
  double time_s = 0.0;
};

class History {
 public:
  History();

  NodeId current() const { return current_; }
  const HistoryNode& node(NodeId id) const { return nodes_.at(id); }
  std::size_t size() const { return nodes_.size() - 1; }  // commands recorded
  bool can_undo() const { return current_ != 0; }
  bool can_redo() const { return !nodes_.at(current_).children.empty(); }

  // Adds a command's delta as a child of the current node and makes it
  // current; or merges it into the current node (one drag, one undo step):
  // only when the merge key is not empty and the same as the current node's,
  // the command is the same, and the current node is the one this History
  // recorded last (merging_into()). Loading, undo, redo, checkout and adopt
  // close it, so an edit never merges into a step of an earlier session (an
  // alternative's tip checked out again, a journal's last record), nor into
  // one it went back to. A merged node keeps its command, takes the last
  // command's parameters and time, and the deltas are combined.
  NodeId record(std::string command, nlohmann::json params, Delta delta, std::string merge_key = {},
                double time_s = 0.0);
  // The node the next record() may merge into, or 0: transient, never saved.
  NodeId merging_into() const { return merge_open_; }

  Status undo(Document& doc);
  // Redo along the most recent branch, or the given child of the current node.
  Status redo(Document& doc, std::optional<NodeId> child = std::nullopt);
  // Moves the document to any node (undoing to the common ancestor, then redoing).
  Status checkout(Document& doc, NodeId target);

  // Names a node (an empty name removes it). Refused: a node that does not
  // exist or the root (0), a name another node has, a name history_name_problem() rejects.
  Status name(NodeId node, std::string name);
  std::optional<NodeId> find(const std::string& name) const;
  // A node as the designer gives it: its number ("12") or its name.
  Result<NodeId> resolve(std::string_view node_or_name) const;
  // Leaves: the tips of all branches.
  std::vector<NodeId> branch_tips() const;
  std::vector<NodeId> path_to(NodeId node) const;  // from the root (excluded) to node

  // The alternatives (see the top of this file), in the order they were started.
  std::vector<Alternative> alternatives() const;
  AlternativePosition alternative_position() const;
  // The node that stepping `step` alternatives on (1) or back (-1) from the
  // current one checks out: the tip of that alternative, wrapping around.
  // Refused when there is only one alternative.
  Result<NodeId> alternative_step_target(int step) const;
  // "version B", or "alternative 2" when it has no name.
  static std::string display_name(const std::vector<Alternative>& alternatives, std::size_t index);
  // For the designer, after a switch and on the HUD: "alternative 2 of 3: version B"
  // (", 2 steps back" when short of the tip); "" when there is only one alternative.
  std::string describe_alternative() const;

  // Replays a node recorded elsewhere (the journal): a new child of the
  // current node, or the current node itself updated by a merged edit.
  Status adopt(Document& doc, const HistoryNode& node);

  nlohmann::json to_json() const;
  static Result<History> from_json(const nlohmann::json& j);
  // A history from its nodes (ids 1, 2, ... in order, each after its parent;
  // children are rebuilt), checked as from_json checks them: for loaders that
  // build nodes themselves (the document database shares states among them).
  static Result<History> from_nodes(std::vector<HistoryNode> nodes, NodeId current);
  static nlohmann::json node_to_json(const HistoryNode& n);
  static Result<HistoryNode> node_from_json(const nlohmann::json& j);

 private:
  std::vector<HistoryNode> nodes_;  // index = id
  NodeId current_ = 0;
  NodeId merge_open_ = 0;  // the node record() made or merged last, until undo/redo/checkout/adopt (0: none)
};

// Compacting a history (see the top of this file).
inline constexpr const char* kCompactedCommand = "history.compacted";
inline constexpr NodeId kDroppedNode = ~NodeId{0};

enum class CompactKind { kBefore, kBranches, kAll };

struct CompactRequest {
  CompactKind kind = CompactKind::kBranches;
  NodeId node = 0;  // kBefore: the step the compacted history starts at
};

// "before:NODE" (NODE a step number or a name, as History::resolve takes it),
// "branches" or "all"; the error says what is wrong and what is taken.
Result<CompactRequest> parse_compact_request(const History& history, std::string_view what);

struct CompactedHistory {
  History history;               // the nodes left, renumbered 1..n in their old order
  bool changed = false;          // false: there was nothing to drop (`history` is the old one)
  NodeId folded_into = 0;        // the old step whose state the new step 1 ("history.compacted") holds; 0: none
  std::size_t folded = 0;        // old steps that step 1 stands for (the path from the root to folded_into)
  std::size_t dropped = 0;       // the other old steps left out (branches, redo steps past the current one)
  std::vector<std::size_t> dropped_alternatives;  // indices into the old history's alternatives(): their tips are gone
  std::vector<NodeId> dropped_names;              // old steps that had a name and are gone (folded or dropped)
  std::vector<NodeId> new_id;                     // by old id: its new id, or kDroppedNode
  // The new id of an old step (kDroppedNode: it is gone). A folded step's
  // state survives only as step 1's when it is folded_into.
  [[nodiscard]] NodeId renumbered(NodeId old) const { return old < new_id.size() ? new_id[old] : kDroppedNode; }
  // How many steps fewer the compacted history has.
  [[nodiscard]] std::size_t removed() const { return dropped + (folded > 0 ? folded - 1 : 0); }
};

// `history` compacted as `request` asks; `doc` is the document at
// history.current() (its objects and settings give the states along the tree),
// and is the document at the compacted history's current step too: compacting
// never changes the document. Refused, with what to do first, when the current
// step would be dropped. Checked before it returns: replaying the compacted
// history from the root to its current step gives `doc`'s objects and settings.
Result<CompactedHistory> compacted(const History& history, const Document& doc, const CompactRequest& request);

}  // namespace spatial::document
