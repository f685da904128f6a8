#include "game/document/history.h"

#include <algorithm>
#include <map>

namespace spatial::document {

using nlohmann::json;

ObjectChange& Transaction::change_for(ObjectId id) {
  for (ObjectChange& c : delta_.objects)
    if (c.id == id) return c;
  ObjectChange c;
  c.id = id;
  c.before = doc_.state(id);
  delta_.objects.push_back(std::move(c));
  return delta_.objects.back();
}

Status Transaction::put(const json& object) {
  if (!object.is_object() || !object.contains("id") || !object["id"].is_number_integer())
    return make_error("transaction: object without an id");
  const ObjectId id = object["id"].get<ObjectId>();
  ObjectChange& c = change_for(id);
  if (Status s = doc_.put(object); !s) return s;
  c.after = doc_.state(id);
  return {};
}

void Transaction::erase(ObjectId id) {
  if (!doc_.contains(id)) return;
  ObjectChange& c = change_for(id);
  doc_.erase(id);
  c.after = nullptr;
}

Status Transaction::set_settings(const json& settings) {
  const json before = doc_.settings_json();
  if (Status s = doc_.set_settings(settings); !s) return s;
  if (delta_.settings_before.is_null()) delta_.settings_before = before;
  delta_.settings_after = doc_.settings_json();
  return {};
}

Delta Transaction::take() {
  // Drop no-op changes (an object written back unchanged).
  std::erase_if(delta_.objects, [](const ObjectChange& c) { return c.before == c.after; });
  if (delta_.settings_before == delta_.settings_after) delta_.settings_before = delta_.settings_after = nullptr;
  return std::move(delta_);
}

Status apply_delta(Document& doc, const Delta& d, bool forward) {
  auto apply = [&](const ObjectChange& c, bool ahead) -> Status {
    try {
      const json& state = (ahead ? c.after : c.before).json();  // a stored state is read now
      if (state.is_null()) {
        doc.erase(c.id);
        return {};
      }
      return doc.put(state);
    } catch (const UnreadableState& e) {
      return make_error(e.what());
    }
  };
  // All or nothing: forward in order, backward in reverse; when a state cannot
  // be put (a damaged one), what was applied is put back as it was.
  std::vector<const ObjectChange*> order;
  order.reserve(d.objects.size());
  for (const ObjectChange& c : d.objects) order.push_back(&c);
  if (!forward) std::reverse(order.begin(), order.end());
  auto roll_back = [&](std::size_t done, const Status& why) -> Status {
    for (std::size_t k = done; k-- > 0;) (void)apply(*order[k], !forward);
    return make_error(why.error().message + " (nothing was changed)");
  };
  for (std::size_t k = 0; k < order.size(); ++k)
    if (Status s = apply(*order[k], forward); !s) return roll_back(k, s);
  const json& settings = forward ? d.settings_after : d.settings_before;
  if (!settings.is_null())
    if (Status s = doc.set_settings(settings); !s) return roll_back(order.size(), s);
  return {};
}

History::History() { nodes_.push_back(HistoryNode{}); }

NodeId History::record(std::string command, json params, Delta delta, std::string merge_key, double time_s) {
  HistoryNode& cur = nodes_[current_];
  // Merge a continuous edit into the current node: the node this history
  // recorded last (nothing was undone, redone or loaded since, so it is a
  // leaf), the same key and the same command, so one drag is one undo step.
  if (!merge_key.empty() && current_ != 0 && merge_open_ == current_ && cur.merge_key == merge_key &&
      cur.command == command && cur.children.empty()) {
    for (ObjectChange& c : delta.objects) {
      auto it = std::find_if(cur.delta.objects.begin(), cur.delta.objects.end(), [&](auto& o) { return o.id == c.id; });
      if (it == cur.delta.objects.end())
        cur.delta.objects.push_back(std::move(c));
      else
        it->after = std::move(c.after);
    }
    if (!delta.settings_after.is_null()) {
      if (cur.delta.settings_before.is_null()) cur.delta.settings_before = delta.settings_before;
      cur.delta.settings_after = delta.settings_after;
    }
    cur.params = std::move(params);
    cur.time_s = time_s;
    return current_;
  }
  merge_open_ = nodes_.size();
  HistoryNode n;
  n.id = nodes_.size();
  n.parent = current_;
  n.command = std::move(command);
  n.params = std::move(params);
  n.delta = std::move(delta);
  n.merge_key = std::move(merge_key);
  n.time_s = time_s;
  nodes_[current_].children.push_back(n.id);
  nodes_.push_back(std::move(n));
  current_ = nodes_.back().id;
  return current_;
}

Status History::undo(Document& doc) {
  if (current_ == 0) return make_error("nothing to undo");
  merge_open_ = 0;
  if (Status s = apply_delta(doc, nodes_[current_].delta, false); !s) return s;
  current_ = nodes_[current_].parent;
  return {};
}

Status History::redo(Document& doc, std::optional<NodeId> child) {
  merge_open_ = 0;
  const auto& kids = nodes_[current_].children;
  if (kids.empty()) return make_error("nothing to redo");
  NodeId next = kids.back();
  if (child) {
    if (std::find(kids.begin(), kids.end(), *child) == kids.end())
      return make_error("node " + std::to_string(*child) + " is not a next step from here");
    next = *child;
  }
  if (Status s = apply_delta(doc, nodes_[next].delta, true); !s) return s;
  current_ = next;
  return {};
}

std::vector<NodeId> History::path_to(NodeId node) const {
  std::vector<NodeId> path;
  for (NodeId n = node; n != 0; n = nodes_.at(n).parent) path.push_back(n);
  std::reverse(path.begin(), path.end());
  return path;
}

Status History::checkout(Document& doc, NodeId target) {
  if (target >= nodes_.size()) return make_error("no history node " + std::to_string(target));
  merge_open_ = 0;
  const std::vector<NodeId> here = path_to(current_), there = path_to(target);
  std::size_t common = 0;
  while (common < here.size() && common < there.size() && here[common] == there[common]) ++common;
  // All or nothing: a step that cannot be applied takes the document back to where it was.
  const NodeId start = current_;
  auto back = [&](const Status& why) -> Status {
    // The way it came, back: up to where this node's path meets the start's, then down to the start
    // (steps that were just applied, so they apply again; a failure stops where it is).
    const std::vector<NodeId> from_start = path_to(start), here = path_to(current_);
    std::size_t meet = 0;
    while (meet < here.size() && meet < from_start.size() && here[meet] == from_start[meet]) ++meet;
    bool ok = true;
    while (ok && path_to(current_).size() > meet) ok = bool(undo(doc));
    for (std::size_t k = meet; ok && k < from_start.size(); ++k) ok = bool(redo(doc, from_start[k]));
    merge_open_ = 0;
    return make_error("checking out step " + std::to_string(target) + ": " + why.error().message +
                      "; the document is back at step " + std::to_string(current_));
  };
  while (path_to(current_).size() > common)
    if (Status s = undo(doc); !s) return back(s);
  for (std::size_t k = common; k < there.size(); ++k)
    if (Status s = redo(doc, there[k]); !s) return back(s);
  return {};
}

std::string history_name_problem(std::string_view name) {
  if (name.find_first_not_of(' ') == std::string_view::npos) return "a name cannot be empty";
  if (name.find_first_not_of("0123456789") == std::string_view::npos)
    return "a name cannot be only digits ('" + std::string(name) + "' would read as a step number)";
  if (name.size() > 64)
    return "a name can have at most 64 characters (this one has " + std::to_string(name.size()) + ")";
  for (char c : name)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
      return "a name cannot hold control characters (tabs, new lines)";
  return "";
}

Status History::name(NodeId node, std::string name) {
  if (node >= nodes_.size()) return make_error("no history node " + std::to_string(node));
  if (node == 0) return make_error("step 0 (the empty document) cannot be named; name a step after it");
  if (!name.empty()) {
    if (std::string problem = history_name_problem(name); !problem.empty()) return make_error(problem);
    if (auto other = find(name); other && *other != node)
      return make_error("the name '" + name + "' is already used (by step " + std::to_string(*other) + ")");
  }
  nodes_[node].name = std::move(name);
  return {};
}

std::optional<NodeId> History::find(const std::string& name) const {
  for (const HistoryNode& n : nodes_)
    if (!n.name.empty() && n.name == name) return n.id;
  return std::nullopt;
}

Result<NodeId> History::resolve(std::string_view text) const {
  if (text.empty()) return make_error("no step given (a step number or a name)");
  if (text.find_first_not_of("0123456789") == std::string_view::npos) {
    NodeId id = 0;
    for (char c : text) id = id * 10 + static_cast<NodeId>(c - '0');
    if (text.size() > 18 || id >= nodes_.size())
      return make_error("there is no step " + std::string(text) + " in the history (it has steps 0 to " +
                        std::to_string(nodes_.size() - 1) + ")");
    return id;
  }
  if (auto id = find(std::string(text))) return *id;
  return make_error("no step is named '" + std::string(text) + "'");
}

std::vector<Alternative> History::alternatives() const {
  std::vector<Alternative> out;
  for (const HistoryNode& n : nodes_) {
    if (n.id == 0 || !n.children.empty()) continue;
    Alternative a;
    a.tip = n.id;
    // Up its own line: while the node is its parent's first child (the root has no line).
    NodeId k = n.id;
    for (;;) {
      if (a.name.empty() && !nodes_[k].name.empty()) a.name = nodes_[k].name;
      const HistoryNode& parent = nodes_[nodes_[k].parent];
      if (parent.id == 0 || parent.children.front() != k) break;
      k = parent.id;
    }
    a.start = k;
    out.push_back(std::move(a));
  }
  std::sort(out.begin(), out.end(), [](const Alternative& a, const Alternative& b) { return a.start < b.start; });
  return out;
}

AlternativePosition History::alternative_position() const {
  AlternativePosition p;
  NodeId tip = current_;
  for (; !nodes_[tip].children.empty(); ++p.steps_back) tip = nodes_[tip].children.back();
  const std::vector<Alternative> all = alternatives();
  p.count = all.size();
  for (std::size_t k = 0; k < all.size(); ++k)
    if (all[k].tip == tip) p.index = k;
  if (p.count == 0) p.steps_back = 0;
  return p;
}

Result<NodeId> History::alternative_step_target(int step) const {
  const std::vector<Alternative> all = alternatives();
  if (all.size() < 2)
    return make_error(all.empty() ? "the history is empty: there are no alternatives yet"
                                  : "there is only one alternative (undo, then draw something else, to start another)");
  const auto n = static_cast<long long>(all.size());
  const long long at = static_cast<long long>(alternative_position().index);
  return all[static_cast<std::size_t>(((at + step) % n + n) % n)].tip;
}

std::string History::display_name(const std::vector<Alternative>& all, std::size_t index) {
  if (index < all.size() && !all[index].name.empty()) return all[index].name;
  return "alternative " + std::to_string(index + 1);
}

std::string History::describe_alternative() const {
  const AlternativePosition p = alternative_position();
  if (p.count < 2) return "";
  const std::vector<Alternative> all = alternatives();
  std::string text = "alternative " + std::to_string(p.index + 1) + " of " + std::to_string(p.count);
  if (!all[p.index].name.empty()) text += ": " + all[p.index].name;
  if (p.steps_back > 0)
    text += ", " + std::to_string(p.steps_back) + (p.steps_back == 1 ? " step back" : " steps back");
  return text;
}

std::vector<NodeId> History::branch_tips() const {
  std::vector<NodeId> out;
  for (const HistoryNode& n : nodes_)
    if (n.children.empty() && n.id != 0) out.push_back(n.id);
  return out;
}

json History::node_to_json(const HistoryNode& n) {
  json objects = json::array();
  for (const ObjectChange& c : n.delta.objects)
    objects.push_back({{"id", c.id}, {"before", c.before.json()}, {"after", c.after.json()}});
  json j = {{"id", n.id},         {"parent", n.parent}, {"command", n.command},
            {"params", n.params.json()}, {"objects", objects}, {"time", n.time_s}};
  if (!n.delta.settings_before.is_null())
    j["settings_before"] = n.delta.settings_before, j["settings_after"] = n.delta.settings_after;
  if (!n.name.empty()) j["name"] = n.name;
  if (!n.merge_key.empty()) j["merge_key"] = n.merge_key;
  return j;
}

Result<HistoryNode> History::node_from_json(const json& n) {
  try {
    HistoryNode node;
    node.id = n.at("id").get<NodeId>();
    node.parent = n.at("parent").get<NodeId>();
    node.command = n.at("command").get<std::string>();
    node.params = n.value("params", json::object());
    for (const json& c : n.at("objects"))
      node.delta.objects.push_back({c.at("id").get<ObjectId>(), ObjectState(c.at("before")), ObjectState(c.at("after"))});
    if (n.contains("settings_before"))
      node.delta.settings_before = n["settings_before"], node.delta.settings_after = n.at("settings_after");
    node.name = n.value("name", "");
    node.merge_key = n.value("merge_key", "");
    node.time_s = n.value("time", 0.0);
    return node;
  } catch (const json::exception& e) {
    return make_error(std::string("history node: ") + e.what());
  }
}

json History::to_json() const {
  json nodes = json::array();
  for (std::size_t k = 1; k < nodes_.size(); ++k) nodes.push_back(node_to_json(nodes_[k]));
  return {{"current", current_}, {"nodes", nodes}};
}

Status History::adopt(Document& doc, const HistoryNode& node) {
  merge_open_ = 0;  // a node recorded elsewhere: never merged into here
  if (node.id == nodes_.size()) {
    if (node.parent != current_)
      return make_error("node " + std::to_string(node.id) + " follows " + std::to_string(node.parent) +
                        ", but the current node is " + std::to_string(current_));
    if (Status s = apply_delta(doc, node.delta, true); !s) return s;
    nodes_[current_].children.push_back(node.id);
    HistoryNode copy = node;
    copy.children.clear();
    nodes_.push_back(std::move(copy));
    current_ = node.id;
    return {};
  }
  if (node.id == current_ && node.id != 0) {  // a merged continuous edit
    if (Status s = apply_delta(doc, nodes_[current_].delta, false); !s) return s;
    if (Status s = apply_delta(doc, node.delta, true); !s) return s;
    HistoryNode& cur = nodes_[current_];
    cur.delta = node.delta;
    cur.params = node.params;
    cur.time_s = node.time_s;
    return {};
  }
  return make_error("node " + std::to_string(node.id) + " does not fit the history (current " +
                    std::to_string(current_) + ", " + std::to_string(nodes_.size() - 1) + " nodes)");
}

Result<History> History::from_nodes(std::vector<HistoryNode> nodes, NodeId current) {
  History h;
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    HistoryNode& node = nodes[k];
    if (node.id != k + 1 || node.parent >= node.id)
      return make_error("history: node " + std::to_string(k) + " is out of order (damaged file?)");
    node.children.clear();
    h.nodes_[node.parent].children.push_back(node.id);
    h.nodes_.push_back(std::move(node));
  }
  h.current_ = current;
  if (h.current_ >= h.nodes_.size())
    return make_error("history: current node " + std::to_string(h.current_) + " does not exist");
  return h;
}

Result<History> History::from_json(const json& j) {
  History h;
  try {
    const json& nodes = j.at("nodes");
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      auto node = node_from_json(nodes[k]);
      if (!node) return node.error();
      if (node->id != k + 1 || node->parent >= node->id)
        return make_error("history: node " + std::to_string(k) + " is out of order (damaged file?)");
      h.nodes_[node->parent].children.push_back(node->id);
      h.nodes_.push_back(std::move(*node));
    }
    h.current_ = j.at("current").get<NodeId>();
    if (h.current_ >= h.nodes_.size())
      return make_error("history: current node " + std::to_string(h.current_) + " does not exist");
  } catch (const json::exception& e) {
    return make_error(std::string("history: ") + e.what());
  }
  return h;
}

// --- Compacting (history.h: see the top of it) ---

namespace {

// A document's objects and settings as the deltas give them: enough to follow
// the tree without a Document (apply_delta's rules, on states).
struct States {
  std::map<ObjectId, ObjectState> objects;
  json settings;

  void apply(const Delta& d, bool forward) {
    auto one = [&](const ObjectChange& c) {
      const ObjectState& state = forward ? c.after : c.before;
      if (state.is_null())
        objects.erase(c.id);
      else
        objects[c.id] = state;
    };
    if (forward) {
      for (const ObjectChange& c : d.objects) one(c);
    } else {
      for (auto it = d.objects.rbegin(); it != d.objects.rend(); ++it) one(*it);
    }
    const json& st = forward ? d.settings_after : d.settings_before;
    if (!st.is_null()) settings = st;
  }
  bool operator==(const States& o) const { return objects == o.objects && settings == o.settings; }
};

States states_of(const Document& doc) {
  States s;
  for (ObjectId id : doc.ids()) s.objects.emplace(id, doc.state(id));
  s.settings = doc.settings_json();
  return s;
}

// From the states at `node` back to the root's (undo all the way).
States undone_to_root(const History& h, NodeId node, States s) {
  const std::vector<NodeId> path = h.path_to(node);
  for (auto it = path.rbegin(); it != path.rend(); ++it) s.apply(h.node(*it).delta, false);
  return s;
}

// From the root's states on to `node` (redo along its path).
States redone_to(const History& h, NodeId node, States s) {
  for (NodeId n : h.path_to(node)) s.apply(h.node(n).delta, true);
  return s;
}

// What turns `from` into `to`, object by object (in id order) and the settings.
Delta delta_between(const States& from, const States& to) {
  Delta d;
  auto a = from.objects.begin(), b = to.objects.begin();
  while (a != from.objects.end() || b != to.objects.end()) {
    if (b == to.objects.end() || (a != from.objects.end() && a->first < b->first)) {
      d.objects.push_back({a->first, a->second, nullptr});
      ++a;
    } else if (a == from.objects.end() || b->first < a->first) {
      d.objects.push_back({b->first, nullptr, b->second});
      ++b;
    } else {
      if (!(a->second == b->second)) d.objects.push_back({a->first, a->second, b->second});
      ++a, ++b;
    }
  }
  if (from.settings != to.settings) d.settings_before = from.settings, d.settings_after = to.settings;
  return d;
}

std::string step_label(const History& h, NodeId id) {
  std::string text = "step " + std::to_string(id);
  if (!h.node(id).name.empty()) text += " \"" + h.node(id).name + "\"";
  return text;
}

}  // namespace

Result<CompactRequest> parse_compact_request(const History& history, std::string_view what) {
  if (what == "branches") return CompactRequest{CompactKind::kBranches, 0};
  if (what == "all") return CompactRequest{CompactKind::kAll, 0};
  constexpr std::string_view kBefore = "before:";
  if (what.substr(0, kBefore.size()) == kBefore) {
    auto node = history.resolve(what.substr(kBefore.size()));
    if (!node) return make_error("cannot compact " + std::string(what) + ": " + node.error().message);
    return CompactRequest{CompactKind::kBefore, *node};
  }
  return make_error("cannot compact '" + std::string(what) +
                    "': say before:NODE (a step number or a name), branches or all");
}

Result<CompactedHistory> compacted(const History& h, const Document& doc, const CompactRequest& request) {
  const std::size_t count = h.size() + 1;  // the nodes, the root included
  const NodeId current = h.current();
  // The fold point: the old step whose state the new history's first step is
  // (0: nothing is folded); keep: the other old steps that stay.
  NodeId fold = 0;
  std::vector<char> keep(count, 0);
  switch (request.kind) {
    case CompactKind::kBefore: {
      fold = request.node;
      if (fold >= count)
        return make_error("there is no step " + std::to_string(fold) + " in the history (it has steps 0 to " +
                          std::to_string(count - 1) + ")");
      NodeId n = current;
      while (n != fold && n != 0) n = h.node(n).parent;
      if (n != fold)
        return make_error("compacting before " + step_label(h, fold) + " would drop the current " +
                          step_label(h, current) + ", which is not step " + std::to_string(fold) +
                          " or a step after it: check out step " + std::to_string(fold) +
                          " or a step after it first, then compact");
      for (NodeId k = fold + 1; k < count; ++k) {  // its descendants (a parent comes before its children)
        const NodeId parent = h.node(k).parent;
        keep[k] = parent == fold || keep[parent];
      }
      break;
    }
    case CompactKind::kBranches: {
      NodeId tip = current;  // the alternative the current step is on: where redo leads
      while (!h.node(tip).children.empty()) tip = h.node(tip).children.back();
      for (NodeId k : h.path_to(tip)) keep[k] = 1;
      break;
    }
    case CompactKind::kAll:
      fold = current;
      break;
  }
  const std::vector<NodeId> fold_path = h.path_to(fold);
  if (fold_path.size() == 1) keep[fold] = 1;  // a first step already holds its state: kept as it is

  const States now = states_of(doc);
  const States root = undone_to_root(h, current, now);

  CompactedHistory out;
  out.new_id.assign(count, kDroppedNode);
  out.new_id[0] = 0;
  std::vector<HistoryNode> nodes;
  if (fold_path.size() >= 2) {
    HistoryNode c;
    c.id = 1;
    c.parent = 0;
    c.command = kCompactedCommand;
    c.params = json{{"steps", fold_path.size()}};
    c.delta = delta_between(root, redone_to(h, fold, root));
    c.name = h.node(fold).name;
    c.time_s = h.node(fold).time_s;
    nodes.push_back(std::move(c));
    out.new_id[fold] = 1;
    out.folded_into = fold;
    out.folded = fold_path.size();
  }
  for (NodeId k = 1; k < count; ++k) {
    if (!keep[k]) continue;
    HistoryNode copy = h.node(k);
    copy.parent = out.new_id[copy.parent];
    if (copy.parent == kDroppedNode)
      return make_error("compacting: step " + std::to_string(k) + " would lose its parent (a damaged history?)");
    copy.id = nodes.size() + 1;
    copy.children.clear();
    out.new_id[k] = copy.id;
    nodes.push_back(std::move(copy));
  }
  if (out.new_id[current] == kDroppedNode)
    return make_error("compacting would drop the current step " + std::to_string(current));

  for (NodeId k = 1; k < count; ++k) {
    if (out.new_id[k] != kDroppedNode) continue;
    if (std::find(fold_path.begin(), fold_path.end(), k) == fold_path.end()) ++out.dropped;
    if (!h.node(k).name.empty()) out.dropped_names.push_back(k);
  }
  const std::vector<Alternative> alternatives = h.alternatives();
  for (std::size_t k = 0; k < alternatives.size(); ++k)
    if (out.new_id[alternatives[k].tip] == kDroppedNode) out.dropped_alternatives.push_back(k);
  out.changed = nodes.size() != h.size();
  if (!out.changed) {
    out.history = h;
    return out;
  }

  auto built = History::from_nodes(std::move(nodes), out.new_id[current]);
  if (!built) return make_error("compacting: " + built.error().message);
  out.history = std::move(*built);
  // The document is unchanged, and undoing all of it still reaches the root's state.
  const NodeId at = out.history.current();
  if (!(redone_to(out.history, at, root) == now) || !(undone_to_root(out.history, at, now) == root))
    return make_error("compacting would change the document (the history does not replay to it: a damaged file?)");
  return out;
}

}  // namespace spatial::document
