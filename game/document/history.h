#pragma once
// Unlimited undo/redo as a tree. Every command's effect is recorded as a
// delta (each touched object's JSON before and after; the settings likewise),
// so undo and redo never re-run a command and cannot drift. A new command
// after an undo starts a branch; old branches stay reachable (checkout) and
// can be named as design alternatives ("version B").
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/result.h"
#include "game/document/document.h"

namespace spatial::document {

struct ObjectChange {
  ObjectId id = 0;
  nlohmann::json before, after;  // null: the object does not exist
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
  void erase(ObjectId id);
  Status set_settings(const nlohmann::json& settings);
  Delta take();

 private:
  ObjectChange& change_for(ObjectId id);
  Document& doc_;
  Delta delta_;
};

// Applies a delta forward (after states) or backward (before states).
Status apply_delta(Document& doc, const Delta& delta, bool forward);

using NodeId = std::uint64_t;  // 0 = the root (the empty document)

struct HistoryNode {
  NodeId id = 0, parent = 0;
  std::string command;  // stable command id, e.g. "stroke.draw"
  nlohmann::json params;
  Delta delta;
  std::vector<NodeId> children;  // in creation order
  std::string name;              // a design alternative's name, if given
  std::string merge_key;         // continuous edits with the same key merge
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

  // Adds a command's delta as a child of the current node (or merges it into
  // the current node when the merge keys match) and makes it current.
  NodeId record(std::string command, nlohmann::json params, Delta delta, std::string merge_key = {},
                double time_s = 0.0);

  Status undo(Document& doc);
  // Redo along the most recent branch, or the given child of the current node.
  Status redo(Document& doc, std::optional<NodeId> child = std::nullopt);
  // Moves the document to any node (undoing to the common ancestor, then redoing).
  Status checkout(Document& doc, NodeId target);

  Status name(NodeId node, std::string name);
  std::optional<NodeId> find(const std::string& name) const;
  // Leaves: the tips of all branches.
  std::vector<NodeId> branch_tips() const;
  std::vector<NodeId> path_to(NodeId node) const;  // from the root (excluded) to node

  // Replays a node recorded elsewhere (the journal): a new child of the
  // current node, or the current node itself updated by a merged edit.
  Status adopt(Document& doc, const HistoryNode& node);

  nlohmann::json to_json() const;
  static Result<History> from_json(const nlohmann::json& j);
  static nlohmann::json node_to_json(const HistoryNode& n);
  static Result<HistoryNode> node_from_json(const nlohmann::json& j);

 private:
  std::vector<HistoryNode> nodes_;  // index = id
  NodeId current_ = 0;
};

}  // namespace spatial::document
