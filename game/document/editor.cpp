#include "game/document/editor.h"

#include <cstdio>

namespace spatial::document {

const CommandInfo* find_command(std::string_view id) {
  for (const CommandInfo& c : CommandRegistry::entries())
    if (c.id == id) return &c;
  return nullptr;
}

std::string Editor::merge_key_prefix() {
  char hex[24];
  std::snprintf(hex, sizeof hex, "%llx/", static_cast<unsigned long long>(doc_.session_block()));
  return hex;
}

Result<Editor::Executed> Editor::execute(std::string_view command, const nlohmann::json& params, std::string merge_key,
                                         double time_s, const nlohmann::json& mirror_plane) {
  const CommandInfo* info = find_command(command);
  if (!info) return make_error("unknown command '" + std::string(command) + "'");
  Transaction tx(doc_);
  CommandContext ctx{doc_, tx, params, {}};
  Status status;
  try {
    status = info->run(ctx);
    if (status) status = keep_mirror_twins(doc_, tx, ctx.created, mirror_plane);
  } catch (const nlohmann::json::exception& e) {
    status = make_error(std::string(command) + ": bad parameters: " + e.what());
  }
  Delta delta = tx.take();
  if (!status) {
    (void)apply_delta(doc_, delta, false);  // back to exactly where we were
    return make_error(std::string(command) + ": " + status.error().message);
  }
  Executed out;
  out.created = std::move(ctx.created);
  for (const ObjectChange& c : delta.objects) out.changed.push_back(c.id);
  if (delta.empty()) {
    out.node = history_.current();
    return out;
  }
  const NodeId before = history_.current();
  if (!merge_key.empty()) merge_key = merge_key_prefix() + merge_key;
  out.node = history_.record(std::string(command), params, std::move(delta), std::move(merge_key), time_s);
  modified_ = true;
  if (observer_) observer_->executed(history_.node(out.node), out.node == before);
  return out;
}

Status Editor::undo() {
  if (Status s = history_.undo(doc_); !s) return s;
  modified_ = true;
  if (observer_) observer_->moved(history_.current());
  return {};
}

Status Editor::redo(std::optional<NodeId> child) {
  if (Status s = history_.redo(doc_, child); !s) return s;
  modified_ = true;
  if (observer_) observer_->moved(history_.current());
  return {};
}

Status Editor::checkout(NodeId node) {
  if (Status s = history_.checkout(doc_, node); !s) return s;
  modified_ = true;
  if (observer_) observer_->moved(history_.current());
  return {};
}

Status Editor::name(NodeId node, std::string name) {
  if (Status s = history_.name(node, name); !s) return s;
  modified_ = true;
  if (observer_) observer_->named(node, name);
  return {};
}

}  // namespace spatial::document
