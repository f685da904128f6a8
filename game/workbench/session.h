#pragma once
// The Session: the application's side of the workbench, never a tool's (tools
// see only workbench.h and the tool API: they queue commands in their outboxes
// and the Session runs them between frames).
//
// It holds the document on the frame's registry, its Editor, and the
// drawables of the objects each command changed (game/view). Linked mirror
// twins are the Editor's to keep (game/document/editor.h: a twin follows
// every command on its object in the same transaction, whoever runs it); the
// Session only asks it for twins of what a request with `mirror` creates
// (mirror drawing, about Workbench::mirror_plane).
#include <string>
#include <vector>

#include "game/document/editor.h"
#include "game/view/document_drawables.h"
#include "game/workbench/workbench.h"

namespace spatial::workbench {

class Session {
 public:
  explicit Session(ecs::Registry& registry, view::ViewStyle style = {});

  document::Document& document() { return doc_; }
  document::Editor& editor() { return editor_; }
  view::DocumentView& view() { return view_; }

  struct Applied {
    std::size_t executed = 0;
    std::vector<std::string> errors;  // "stroke.draw: <why>": the command was skipped, nothing changed
    std::vector<document::ObjectId> created;
    std::vector<std::string> notices;  // the outboxes' notices, in outbox order
  };
  // Executes and empties every registered outbox present in `resources`, then
  // mirrors the document's workspace into the Workspace resource. Call between
  // frames. The pseudo-commands "history.undo" and "history.redo" step the
  // history; the alternatives (game/document/history.h) are reached with
  //   "history.alternative" {"step": 1 | -1}   the next / previous one's tip, wrapping
  //   "history.checkout"    {"node": N | "name"}
  //   "history.name"        {"node": N | "name" (optional: the current node), "name": "version B"}
  // each journaled like a command; a switch posts a notice naming the
  // alternative ("alternative 2 of 3: version B"), a refusal an error.
  Applied apply(frame::Resources& resources);
  // Executes and empties one outbox.
  Applied apply(CommandOutbox& outbox);
  Status undo();
  Status redo();
  // Moves the document to any history node, refreshing what changed on the way.
  Status checkout(document::NodeId node);
  // Checks out the tip of the alternative `step` on (1) or back (-1), wrapping.
  Status step_alternative(int step);
  Status name(document::NodeId node, std::string name);
  // Re-attaches every object's drawables (after loading).
  void refresh_all();

 private:
  void refresh(const document::Delta& delta);
  // One history pseudo-command ("history.*"); false when `r` is not one.
  bool apply_history(const CommandRequest& r, Applied& out);
  Result<document::Editor::Executed> run(const std::string& command, const nlohmann::json& params,
                                         const std::string& key, double time_s,
                                         const nlohmann::json& mirror_plane = nullptr);
  ecs::Registry& registry_;
  glm::dvec4 mirror_plane_ = CarPackage{}.centre_plane();
  document::Document doc_;
  document::Editor editor_;
  view::DocumentView view_;
};

}  // namespace spatial::workbench
