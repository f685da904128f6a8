// spatial-sketch history DOC [--list | --checkout NODE | --name NODE NAME |
// --compact WHAT]: the undo tree and its alternatives
// (game/document/history.h) from the command line. --list (the default)
// prints the tree; --checkout moves the document to a step and saves it;
// --name names a step and saves. NODE is a step number or a name.
//
// --compact drops history the designer no longer wants (history.h,
// compacted(); the document itself never changes):
//   before:NODE  the steps up to NODE become one step, "history.compacted"
//                (the document as it was at NODE; undoing it empties the
//                document), then NODE's later steps; branches that do not
//                pass through NODE are dropped
//   branches     only the alternative the current step is on, all its steps
//   all          only the document as it is: one history.compacted step
// A request that would drop the current step is refused (check out first).
// The file is first copied to DOC.bak1 (older backups shift to .bak2,
// .bak3), then written anew beside it and renamed over it (so it shrinks);
// the output says what was dropped (steps, alternatives, names), how the
// current step and the named steps and tips were renumbered, and the file's
// size before and after. Run it with the document closed: a session that has
// it open goes on with the old numbering.
//
// A document with unsaved work in DOC.journal, or one that loaded with
// damaged parts, is not rewritten: the message says why and what to do first.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include "engine/cli/subcommand.h"
#include "game/document/document_file.h"
#include "game/document/history.h"
#include "game/document/document_open.h"
#include "game/document/journal.h"

namespace spatial::document {
namespace {

int fail(const std::string& message) {
  std::cerr << "spatial-sketch history: error: " << message << "\n";
  return cli::kExitFailure;
}

// "[current, tip of alternative 2: version B]", or "" when neither.
std::string tags_of(const History& history, const std::vector<Alternative>& alternatives, NodeId id) {
  std::vector<std::string> tags;
  if (id == history.current()) tags.push_back("current");
  for (std::size_t k = 0; k < alternatives.size(); ++k)
    if (alternatives[k].tip == id) {
      std::string tip = "tip of alternative " + std::to_string(k + 1);
      if (!alternatives[k].name.empty()) tip += ": " + alternatives[k].name;
      tags.push_back(std::move(tip));
    }
  if (tags.empty()) return "";
  std::string out = "  [";
  for (std::size_t k = 0; k < tags.size(); ++k) out += (k ? ", " : "") + tags[k];
  return out + "]";
}

// The tree, one step a line in the order they were made: a branch is
// indented under the step it leaves from.
void print_tree(const std::string& path, const History& history) {
  const std::vector<Alternative> alternatives = history.alternatives();
  std::printf("%s: %zu steps in the history, %zu alternative%s, at step %llu", path.c_str(), history.size(),
              alternatives.size(), alternatives.size() == 1 ? "" : "s",
              static_cast<unsigned long long>(history.current()));
  if (const std::string where = history.describe_alternative(); !where.empty()) std::printf(" (%s)", where.c_str());
  std::printf("\n");
  std::vector<std::pair<NodeId, int>> stack = {{0, 0}};  // node, indent (no recursion: histories are long)
  while (!stack.empty()) {
    const auto [id, indent] = stack.back();
    stack.pop_back();
    const HistoryNode& n = history.node(id);
    std::string line(static_cast<std::size_t>(2 + 2 * indent), ' ');
    line += std::to_string(id) + " " + (id == 0 ? std::string("(the empty document)") : n.command);
    if (const nlohmann::json& p = n.params.json();
        n.command == "compound" && p.is_object() && p.contains("steps") && p["steps"].is_array())
      line += " (" + (p.contains("name") && p["name"].is_string() ? p["name"].get<std::string>() : std::string("?")) +
              ": " + std::to_string(p["steps"].size()) + " commands)";
    if (!n.name.empty()) line += " \"" + n.name + "\"";
    std::printf("%s%s\n", line.c_str(), tags_of(history, alternatives, id).c_str());
    const int child_indent = n.children.size() > 1 ? indent + 1 : indent;
    for (auto it = n.children.rbegin(); it != n.children.rend(); ++it) stack.emplace_back(*it, child_indent);
  }
  if (alternatives.size() > 1) {
    std::printf("alternatives (in the order they were started):\n");
    for (std::size_t k = 0; k < alternatives.size(); ++k)
      std::printf("  %zu: %s, tip at step %llu\n", k + 1, History::display_name(alternatives, k).c_str(),
                  static_cast<unsigned long long>(alternatives[k].tip));
  }
}

class HistoryCommand final : public cli::Subcommand {
 public:
  void configure(CLI::App& app) override {
    app.add_option("DOC", doc_, "Document file")->required();
    auto* list =
        app.add_flag("--list", list_, "Print the history tree, its alternatives and the current step (the default)");
    checkout_option_ =
        app.add_option("--checkout", checkout_, "Move the document to step NODE (a number or a name) and save it")
            ->type_name("NODE");
    name_option_ = app.add_option("--name", name_, "Give step NODE (a number or a name) the name NAME and save")
                       ->expected(2)
                       ->type_name("NODE NAME");
    compact_option_ =
        app.add_option("--compact", compact_,
                       "Drop history, keep the document: before:NODE (the steps up to NODE become one step, "
                       "\"history.compacted\", and branches not through NODE go), branches (keep only the "
                       "alternative the current step is on) or all (keep only the document as it is); the file "
                       "is backed up to DOC.bak1 first, then rewritten")
            ->type_name("WHAT")
            ->check(CLI::Validator(
                [](std::string& what) -> std::string {
                  if (what == "branches" || what == "all" || (what.rfind("before:", 0) == 0 && what.size() > 7))
                    return "";
                  return "expected before:NODE (a step number or a name), branches or all, not '" + what + "'";
                },
                "", "compact request"));
    list->excludes(checkout_option_)->excludes(name_option_)->excludes(compact_option_);
    checkout_option_->excludes(list)->excludes(name_option_)->excludes(compact_option_);
    name_option_->excludes(list)->excludes(checkout_option_)->excludes(compact_option_);
    compact_option_->excludes(list)->excludes(checkout_option_)->excludes(name_option_);
  }

  int run() override {
    ecs::Registry reg;
    Document doc(reg);
    History history;
    auto loaded = load_document(doc_, doc, history);
    if (!loaded) return fail(loaded.error().message);
    const std::string journal_path = doc_ + ".journal";
    const bool unsaved = journal_has_records(journal_path);
    const bool checking_out = checkout_option_->count() > 0;
    const bool compacting = compact_option_->count() > 0;
    if (!checking_out && !compacting && name_option_->count() == 0) {
      for (const std::string& p : loaded->problems) std::cerr << "spatial-sketch history: warning: " << p << "\n";
      print_tree(doc_, history);
      if (unsaved)
        std::printf("unsaved work from a crash is waiting in %s (not shown; spatial-sketch edit or run recovers it)\n",
                    journal_path.c_str());
      return cli::kExitOk;
    }
    // Rewriting the file: never over unsaved work, never dropping damaged parts.
    if (unsaved)
      return fail(journal_path +
                  " holds unsaved work (from a crash or a failed edit) that this file does not have. "
                  "Recover it first (spatial-sketch run --open " +
                  doc_ + ", or spatial-sketch edit " + doc_ +
                  " --commands with an empty list []), then run history again; nothing was changed");
    if (!loaded->problems.empty())
      return fail(doc_ + " loaded with damaged parts (" + loaded->problems.front() +
                  (loaded->problems.size() > 1 ? ", ..." : "") +
                  "); history does not rewrite it, so nothing of it is lost. Nothing was changed");
    if (compacting) return compact(doc, history, *loaded);

    if (checking_out) {
      auto node = history.resolve(checkout_);
      if (!node) return fail(node.error().message + " (spatial-sketch history " + doc_ + " --list shows the steps)");
      if (*node == history.current()) {
        std::printf("%s: already at step %llu; nothing to change\n", doc_.c_str(),
                    static_cast<unsigned long long>(*node));
        return cli::kExitOk;
      }
      if (Status s = history.checkout(doc, *node); !s)
        return fail("cannot check out step " + checkout_ + ": " + s.error().message);
    } else {
      auto node = history.resolve(name_[0]);
      if (!node) return fail(node.error().message + " (spatial-sketch history " + doc_ + " --list shows the steps)");
      if (const std::string problem = history_name_problem(name_[1]); !problem.empty())
        return fail("cannot name step " + name_[0] + ": " + problem);
      if (Status s = history.name(*node, name_[1]); !s)
        return fail("cannot name step " + name_[0] + ": " + s.error().message);
    }
    if (loaded->database) {
      // The database takes the change as the editor would give it: one transaction.
      auto store = store::DocumentStore::open(doc_, doc2_, history2_);
      if (!store) return fail(store.error().message + " (nothing was changed)");
      if (checking_out) {
        if (Status s = history2_.checkout(doc2_, history.current()); !s)
          return fail("cannot check out step " + checkout_ + ": " + s.error().message);
        (*store)->moved(history2_.current());
      } else {
        const NodeId node = *history.find(name_[1]);
        if (Status s = history2_.name(node, name_[1]); !s) return fail(s.error().message);
        (*store)->named(node, name_[1]);
      }
      if (!(*store)->error().empty()) return fail((*store)->error() + " (not saved; the file is as it was)");
    } else if (auto migrated = migrate_to_database(doc_, doc, history, loaded->unknown_fields); !migrated) {
      return fail(migrated.error().message + " (not saved; the file is as it was)");
    } else {
      std::printf("%s was a document of version 1; it is now a database (the original is kept as %s)\n",
                  doc_.c_str(), migrated->original_kept.c_str());
    }
    if (checking_out) {
      const std::string where = history.describe_alternative();
      std::printf("%s: at step %llu%s; saved\n", doc_.c_str(), static_cast<unsigned long long>(history.current()),
                  where.empty() ? "" : (" (" + where + ")").c_str());
    } else {
      std::printf("%s: step %llu is named \"%s\"; saved\n", doc_.c_str(),
                  static_cast<unsigned long long>(*history.find(name_[1])), name_[1].c_str());
    }
    return cli::kExitOk;
  }

 private:
  // --compact (see the top of this file): `doc` and `history` are what DOC holds.
  int compact(Document& doc, const History& history, const LoadReport& loaded) {
    auto request = parse_compact_request(history, compact_);
    if (!request)  // (the form was checked by the option: a step that is not there)
      return fail(request.error().message + " (spatial-sketch history " + doc_ + " --list shows the steps)");
    auto result = compacted(history, doc, *request);
    if (!result) {
      std::string message = result.error().message;
      if (request->kind == CompactKind::kBefore && message.find("check out") != std::string::npos)
        message += " (spatial-sketch history " + doc_ + " --checkout " + std::to_string(request->node) + ")";
      return fail(message + "; nothing was changed");
    }
    if (!result->changed) {
      std::printf("%s: nothing to compact (%s); the file is unchanged\n", doc_.c_str(),
                  request->kind == CompactKind::kBefore
                      ? (request->node == 0 ? "every step comes after step 0"
                                            : "step " + std::to_string(request->node) +
                                                  " is a first step and every branch passes through it")
                            .c_str()
                  : request->kind == CompactKind::kBranches ? "there is only one alternative"
                                                            : "the history holds only the document as it is");
      return cli::kExitOk;
    }
    const std::uintmax_t bytes_before = file_bytes(doc_);
    std::string kept;
    if (loaded.database) {
      {  // The previous file first, as it is (SQLite's online backup), beside the older backups.
        auto store = store::DocumentStore::open(doc_, doc2_, history2_);
        if (!store) return fail(store.error().message + "; nothing was changed");
        if (Status s = rotate_backups(**store); !s) return fail(s.error().message + "; the document was not changed");
      }  // closed before the file is replaced
      kept = doc_ + ".bak1";
      // Written whole beside it (one transaction), then renamed over it: DOC is
      // the whole old or the whole new document, and no larger than it needs to be.
      if (Status s = write_database(doc_, doc, result->history, loaded.unknown_fields); !s)
        return fail(s.error().message + " (not saved; the file is as it was, and " + kept + " is a copy of it)");
    } else {
      History written = result->history;
      auto migrated = migrate_to_database(doc_, doc, written, loaded.unknown_fields);
      if (!migrated) return fail(migrated.error().message + " (not saved; the file is as it was)");
      kept = migrated->original_kept;
      std::printf("%s was a document of version 1; it is now a database (the original is kept as %s)\n", doc_.c_str(),
                  kept.c_str());
    }
    // Read back: what is in the file now is the document, with the compacted history.
    {
      ecs::Registry reg;
      Document back(reg);
      History back_history;
      auto reread = load_document(doc_, back, back_history);
      if (!reread || !reread->problems.empty() || back.hash() != doc.hash() ||
          back_history.to_json() != result->history.to_json())
        return fail("the compacted file " + doc_ + " does not read back as written (" +
                    (reread ? (reread->problems.empty() ? std::string("it differs") : reread->problems.front())
                            : reread.error().message) +
                    "); the previous file is " + kept);
    }
    print_compacted(history, *request, *result, bytes_before, file_bytes(doc_), kept);
    return cli::kExitOk;
  }

  static std::uintmax_t file_bytes(const std::string& path) {
    std::error_code ec;
    std::uintmax_t bytes = 0;
    for (const char* suffix : {"", "-wal"}) {
      const std::uintmax_t n = std::filesystem::file_size(path + suffix, ec);
      if (!ec) bytes += n;
    }
    return bytes;
  }

  void print_compacted(const History& old, const CompactRequest& request, const CompactedHistory& c,
                       std::uintmax_t bytes_before, std::uintmax_t bytes_after, const std::string& kept) const {
    const History& now = c.history;
    const std::vector<Alternative> old_alternatives = old.alternatives(), alternatives = now.alternatives();
    auto step = [&](NodeId id) {
      std::string text = "step " + std::to_string(id);
      if (!old.node(id).name.empty()) text += " \"" + old.node(id).name + "\"";
      return text;
    };
    switch (request.kind) {
      case CompactKind::kBefore:
        std::printf("%s: compacted before %s\n", doc_.c_str(), step(request.node).c_str());
        break;
      case CompactKind::kBranches:
        std::printf("%s: compacted to the alternative the current step is on\n", doc_.c_str());
        break;
      case CompactKind::kAll:
        std::printf("%s: compacted to the document as it is (%s)\n", doc_.c_str(), step(old.current()).c_str());
        break;
    }
    if (c.folded_into != 0)
      std::printf(
          "  the %zu steps from the empty document to step %llu are now step 1, %s: the document as it was at step "
          "%llu (undoing it empties the document)\n",
          c.folded, static_cast<unsigned long long>(c.folded_into), kCompactedCommand,
          static_cast<unsigned long long>(c.folded_into));
    if (c.dropped > 0) {
      std::string which;
      for (std::size_t k : c.dropped_alternatives)
        which += std::string(which.empty() ? "" : ", ") + History::display_name(old_alternatives, k) +
                 " (tip at step " + std::to_string(old_alternatives[k].tip) + ")";
      std::printf("  dropped %zu step%s", c.dropped, c.dropped == 1 ? "" : "s");
      if (!which.empty())
        std::printf(" on %zu alternative%s%s: %s", c.dropped_alternatives.size(),
                    c.dropped_alternatives.size() == 1 ? "" : "s",
                    request.kind == CompactKind::kBefore
                        ? (" that do" + std::string(c.dropped_alternatives.size() == 1 ? "es" : "") +
                           " not pass through step " + std::to_string(request.node))
                              .c_str()
                        : "",
                    which.c_str());
      if (request.kind == CompactKind::kAll && !old.node(old.current()).children.empty())
        std::printf("%s the steps after the current one (its redo) among them", which.empty() ? "," : ";");
      std::printf("\n");
    }
    if (!c.dropped_names.empty()) {
      std::string names;
      for (NodeId id : c.dropped_names)
        names +=
            std::string(names.empty() ? "" : ", ") + "\"" + old.node(id).name + "\" (step " + std::to_string(id) + ")";
      std::printf("  names gone with their steps: %s\n", names.c_str());
    }
    // The current step, the tips and the named steps: old number -> new.
    std::vector<NodeId> old_of(now.size() + 1, 0);
    for (NodeId k = 0; k < c.new_id.size(); ++k)
      if (c.new_id[k] != kDroppedNode) old_of[c.new_id[k]] = k;
    std::vector<char> shown(now.size() + 1, 0);
    if (now.current() != 0) shown[now.current()] = 1;
    for (const Alternative& a : alternatives) shown[a.tip] = 1;
    for (NodeId k = 1; k <= now.size(); ++k)
      if (!now.node(k).name.empty()) shown[k] = 1;
    std::printf("  renumbered (old -> new):\n");
    if (now.current() == 0)
      std::printf("    %llu -> 0 (the empty document)  [current]\n", static_cast<unsigned long long>(old.current()));
    for (NodeId k = 1; k <= now.size(); ++k) {
      if (!shown[k]) continue;
      std::string line = "    " + std::to_string(old_of[k]) + " -> " + std::to_string(k) + " " + now.node(k).command;
      if (!now.node(k).name.empty()) line += " \"" + now.node(k).name + "\"";
      std::printf("%s%s\n", line.c_str(), tags_of(now, alternatives, k).c_str());
    }
    std::printf(
        "  %zu step%s -> %zu (%zu fewer), %zu alternative%s -> %zu; %ju -> %ju bytes; the previous file is kept as "
        "%s; saved\n",
        old.size(), old.size() == 1 ? "" : "s", now.size(), c.removed(), old_alternatives.size(),
        old_alternatives.size() == 1 ? "" : "s", alternatives.size(), bytes_before, bytes_after, kept.c_str());
  }

  ecs::Registry reg2_;
  Document doc2_{reg2_};  // the database's own copy, which its store follows
  History history2_;
  std::string doc_, checkout_, compact_;
  std::vector<std::string> name_;
  bool list_ = false;
  CLI::Option* checkout_option_ = nullptr;
  CLI::Option* name_option_ = nullptr;
  CLI::Option* compact_option_ = nullptr;
};

}  // namespace
}  // namespace spatial::document

SPATIAL_REGISTER_SUBCOMMAND("spatial-sketch", "history",
                            "The undo tree: list its alternatives, check out or name a step, compact it, and save",
                            spatial::document::HistoryCommand)
