#include "game/workbench/session.h"

#include <algorithm>

namespace spatial::workbench {

Session::Session(ecs::Registry& registry, view::ViewStyle style)
    : registry_(registry), doc_(registry), editor_(doc_), view_(style) {}

Result<document::Editor::Executed> Session::run(const std::string& command, const nlohmann::json& params,
                                                const std::string& key, double time_s,
                                                const nlohmann::json& mirror_plane) {
  auto done = editor_.execute(command, params, key, time_s, mirror_plane);
  if (done) refresh(editor_.history().node(done->node).delta);
  return done;
}

Session::Applied Session::apply(frame::Resources& resources) {
  if (const Workbench* bench = resources.try_get<Workbench>()) mirror_plane_ = bench->mirror_plane;
  std::vector<const OutboxInfo*> boxes;
  for (const OutboxInfo& info : OutboxRegistry::entries()) boxes.push_back(&info);
  std::sort(boxes.begin(), boxes.end(), [](const OutboxInfo* a, const OutboxInfo* b) { return a->name < b->name; });
  Applied all;
  for (const OutboxInfo* info : boxes) {
    CommandOutbox* box = info->find(resources);
    if (!box) continue;
    all.notices.insert(all.notices.end(), std::make_move_iterator(box->notices.begin()),
                       std::make_move_iterator(box->notices.end()));
    box->notices.clear();
    if (box->requests.empty()) continue;
    Applied one = apply(*box);
    all.executed += one.executed;
    all.errors.insert(all.errors.end(), one.errors.begin(), one.errors.end());
    all.created.insert(all.created.end(), one.created.begin(), one.created.end());
    all.notices.insert(all.notices.end(), one.notices.begin(), one.notices.end());
  }
  if (Workspace* w = resources.try_get<Workspace>(); w && w->to_screen != doc_.settings().workspace)
    w->set(doc_.settings().workspace);
  // The designer's view choices that change how the document is drawn.
  if (const Workbench* bench = resources.try_get<Workbench>(); bench && bench->view.zebra != view_.style().zebra) {
    view::ViewStyle style = view_.style();
    style.zebra = bench->view.zebra;
    view_.set_style(style);
    refresh_all();
  }
  if (LayerState* layers = resources.try_get<LayerState>()) {
    layers->layers.clear();
    for (const document::ObjectId id : doc_.ids())
      if (const auto* l = registry_.try_get<document::Layer>(doc_.entity(id)))
        layers->layers.push_back({id, l->name, l->visible, l->locked});
    layers->active = doc_.settings().active_layer;
  }
  return all;
}

Session::Applied Session::apply(CommandOutbox& queue) {
  Applied out;
  std::vector<CommandRequest> requests = std::move(queue.requests);
  queue.requests.clear();
  const nlohmann::json plane = {mirror_plane_.x, mirror_plane_.y, mirror_plane_.z, mirror_plane_.w};
  for (const CommandRequest& r : requests) {
    if (apply_history(r, out)) continue;
    // Linked twins are kept by the editor, in the command's own transaction
    // (game/document/editor.h); mirror drawing asks it for twins of what the
    // command makes. The editor scopes merge keys to this session.
    auto done = run(r.command, r.params, r.merge_key, r.time_s, r.mirror ? plane : nlohmann::json());
    if (!done) {
      // The editor's message may name the command already ("surface.create_coons: ...").
      const std::string& why = done.error().message;
      out.errors.push_back(why.rfind(r.command + ":", 0) == 0 ? why : r.command + ": " + why);
      continue;
    }
    ++out.executed;
    out.created.insert(out.created.end(), done->created.begin(), done->created.end());
  }
  return out;
}

Status Session::undo() {
  const document::NodeId undone = editor_.history().current();
  if (Status s = editor_.undo(); !s) return s;
  refresh(editor_.history().node(undone).delta);
  return {};
}

Status Session::redo() {
  if (Status s = editor_.redo(); !s) return s;
  refresh(editor_.history().node(editor_.history().current()).delta);
  return {};
}

namespace {

// A history node named in a pseudo-command's parameters: a number or a name.
Result<document::NodeId> node_param(const document::History& history, const nlohmann::json& params) {
  const auto it = params.find("node");
  if (it == params.end()) return make_error("needs a \"node\" (a step number or a name)");
  if (it->is_number_unsigned() || (it->is_number_integer() && it->get<std::int64_t>() >= 0))
    return history.resolve(std::to_string(it->get<document::NodeId>()));
  if (it->is_string()) return history.resolve(it->get<std::string>());
  return make_error("\"node\" must be a step number or a name, got " + it->dump());
}

std::string where_now(const document::History& history) {
  std::string text = history.describe_alternative();
  return text.empty() ? "at step " + std::to_string(history.current()) : text;
}

}  // namespace

bool Session::apply_history(const CommandRequest& r, Applied& out) {
  if (r.command.rfind("history.", 0) != 0) return false;
  const document::History& history = editor_.history();
  Status s;
  if (r.command == "history.undo") {
    const document::NodeId undone = history.current();
    if (s = undo(); s) out.notices.push_back("undone: " + history.node(undone).command);
  } else if (r.command == "history.redo") {
    if (s = redo(); s) out.notices.push_back("redone: " + history.node(history.current()).command);
  } else if (r.command == "history.alternative") {
    const auto step = r.params.find("step");
    if (step == r.params.end() || !step->is_number_integer() || (*step != 1 && *step != -1))
      s = make_error("\"step\" must be 1 (the next alternative) or -1 (the previous one), got " +
                     (step == r.params.end() ? std::string("nothing") : step->dump()));
    else if (s = step_alternative(step->get<int>()); s)
      out.notices.push_back(where_now(history));
  } else if (r.command == "history.checkout") {
    auto node = node_param(history, r.params);
    if (!node)
      s = node.error();
    else if (s = checkout(*node); s)
      out.notices.push_back(where_now(history));
  } else if (r.command == "history.name") {
    auto node = r.params.contains("node") ? node_param(history, r.params) : Result<document::NodeId>(history.current());
    const auto name = r.params.find("name");
    if (!node)
      s = node.error();
    else if (name == r.params.end() || !name->is_string())
      s = make_error("needs a \"name\" (text such as \"version B\")");
    else if (const std::string problem = document::history_name_problem(name->get<std::string>()); !problem.empty())
      s = make_error(problem);
    else if (s = this->name(*node, name->get<std::string>()); s)
      out.notices.push_back("named step " + std::to_string(*node) + ": " + name->get<std::string>());
  } else {
    s = make_error(
        "there is no such history command (history.undo, history.redo, history.alternative, "
        "history.checkout, history.name)");
  }
  if (!s)
    out.errors.push_back(r.command + ": " + s.error().message);
  else
    ++out.executed;
  return true;
}

Status Session::checkout(document::NodeId node) {
  const document::History& history = editor_.history();
  if (node > history.size()) return make_error("there is no step " + std::to_string(node) + " in the history");
  // What changes on the way: every node undone or redone between here and there.
  const std::vector<document::NodeId> here = history.path_to(history.current()), there = history.path_to(node);
  std::size_t common = 0;
  while (common < here.size() && common < there.size() && here[common] == there[common]) ++common;
  bool everything = false;
  std::vector<document::ObjectId> touched;
  auto is_layer = [](const nlohmann::json& o) { return o.is_object() && o.value("kind", "") == document::kLayer; };
  for (const auto* path : {&here, &there})
    for (std::size_t k = common; k < path->size(); ++k) {
      const document::Delta& d = history.node((*path)[k]).delta;
      everything = everything || !d.settings_before.is_null();
      for (const document::ObjectChange& c : d.objects) {
        everything = everything || is_layer(c.before.json()) || is_layer(c.after.json());
        touched.push_back(c.id);
      }
    }
  if (Status s = editor_.checkout(node); !s) return s;
  if (everything) {
    refresh_all();
    return {};
  }
  std::sort(touched.begin(), touched.end());
  touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
  for (const document::ObjectId id : touched) view_.attach(doc_, id);
  return {};
}

Status Session::step_alternative(int step) {
  auto target = editor_.history().alternative_step_target(step);
  if (!target) return target.error();
  return checkout(*target);
}

Status Session::name(document::NodeId node, std::string name) { return editor_.name(node, std::move(name)); }

void Session::refresh_all() { view_.attach_all(doc_); }

void Session::refresh(const document::Delta& delta) {
  // A layer's visibility or the workspace transform touches everything drawn.
  bool everything = !delta.settings_before.is_null();
  for (const document::ObjectChange& c : delta.objects)
    everything = everything || (c.after.json().is_object() && c.after.json().value("kind", "") == document::kLayer);
  if (everything) {
    refresh_all();
    return;
  }
  // Removed objects took their entity (and drawables) with them.
  for (const document::ObjectChange& c : delta.objects) view_.attach(doc_, c.id);
}

}  // namespace spatial::workbench
