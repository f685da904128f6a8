// spatial-sketch history DOC [--list | --checkout NODE | --name NODE NAME]:
// the undo tree and its alternatives (game/document/history.h) from the
// command line. --list (the default) prints the tree; --checkout moves the
// document to a step and saves it; --name names a step and saves. NODE is a
// step number or a name. A document with unsaved work in DOC.journal, or one
// that loaded with damaged parts, is not rewritten: the message says why and
// what to do first.
#include <CLI/CLI.hpp>
#include <cstdio>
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
    list->excludes(checkout_option_)->excludes(name_option_);
    checkout_option_->excludes(list)->excludes(name_option_);
    name_option_->excludes(list)->excludes(checkout_option_);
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
    if (!checking_out && name_option_->count() == 0) {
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
  ecs::Registry reg2_;
  Document doc2_{reg2_};  // the database's own copy, which its store follows
  History history2_;
  std::string doc_, checkout_;
  std::vector<std::string> name_;
  bool list_ = false;
  CLI::Option* checkout_option_ = nullptr;
  CLI::Option* name_option_ = nullptr;
};

}  // namespace
}  // namespace spatial::document

SPATIAL_REGISTER_SUBCOMMAND("spatial-sketch", "history",
                            "The undo tree: list its alternatives, check out or name a step, and save",
                            spatial::document::HistoryCommand)
