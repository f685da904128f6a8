// The document's costs: saving and loading a document of 2,000 strokes (200
// samples each) and 50 surfaces, its file size, and executing and undoing a
// command. The BM_Day_ benchmarks (issue 16) measure a designer's day with
// its whole history (day_document.h) on today's code: file size, open, peak
// resident memory while opening, stroke.draw and a drag frame committed with
// the journal, an autosave.
#include <benchmark/benchmark.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <thread>
#include <map>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string_view>

#include "engine/core/json_text.h"
#include "game/document/document_file.h"
#include "game/document/document_open.h"
#include "game/document/editor.h"
#include "game/document/journal.h"
#include "tests/bench/studio_document.h"
#include "game/document/ribbon_cage.h"
#include "engine/geom/subdivision_surface.h"
#include "tests/bench/day_document.h"

extern char** environ;

namespace {

using namespace spatial;
using namespace spatial::document;
using nlohmann::json;

void fill(Document& doc) {
  (void)doc.put({{"id", 1}, {"kind", "layer"}, {"name", "body"}, {"visible", true}, {"locked", false}});
  for (int s = 0; s < 2000; ++s) {
    json samples = json::array();
    std::vector<geom::Vec3> pts;
    for (int k = 0; k < 200; ++k) {
      const geom::Vec3 p(2.0 * k, 100.0 * std::sin(0.01 * k + s), 0.1 * s);
      samples.push_back({k / 120.0, p.x, p.y, p.z, 1.0, 0.0, 0.0, 0.0});
    }
    geom::NurbsCurve c = geom::make_clamped_curve(3, {{0, 0, 0.1 * s},
                                                      {100, 50, 0.1 * s},
                                                      {200, -50, 0.1 * s},
                                                      {300, 0, 0.1 * s},
                                                      {400, 20, 0.1 * s},
                                                      {500, 0, 0.1 * s},
                                                      {600, 10, 0.1 * s},
                                                      {700, 0, 0.1 * s}});
    (void)doc.put(
        {{"id", 10 + s}, {"kind", "stroke"}, {"layer", 1}, {"samples", samples}, {"curve", curve_to_json(c)}});
  }
  for (int s = 0; s < 50; ++s) {
    std::vector<geom::Vec3> net;
    for (int i = 0; i < 8; ++i)
      for (int j = 0; j < 8; ++j) net.emplace_back(40.0 * i, 40.0 * j, 10.0 * std::sin(i + j + s));
    (void)doc.put({{"id", 5000 + s},
                   {"kind", "surface"},
                   {"layer", 1},
                   {"surface", surface_to_json(geom::make_clamped_surface(3, 3, 8, 8, net))},
                   {"construction", "imported"}});
  }
}

std::string bench_path() {
  return (std::filesystem::temp_directory_path() / ("bench_doc_" + std::to_string(::getpid()) + ".ssk")).string();
}

void BM_SaveDocument_2000Strokes50Surfaces(benchmark::State& state) {
  ecs::Registry reg;
  Document doc(reg);
  fill(doc);
  History history;
  const std::string path = bench_path();
  for (auto _ : state) {
    if (!save_document(path, doc, history, {.backups = 0})) state.SkipWithError("save failed");
  }
  state.counters["file_MB"] = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
  std::filesystem::remove(path);
}
BENCHMARK(BM_SaveDocument_2000Strokes50Surfaces)->Unit(benchmark::kMillisecond);

void BM_LoadDocument_2000Strokes50Surfaces(benchmark::State& state) {
  const std::string path = bench_path();
  {
    ecs::Registry reg;
    Document doc(reg);
    fill(doc);
    (void)save_document(path, doc, History(), {.backups = 0});
  }
  for (auto _ : state) {
    ecs::Registry reg;
    Document doc(reg);
    History history;
    if (!load_document(path, doc, history)) state.SkipWithError("load failed");
    benchmark::DoNotOptimize(doc.size());
  }
  std::filesystem::remove(path);
}
BENCHMARK(BM_LoadDocument_2000Strokes50Surfaces)->Unit(benchmark::kMillisecond);

void BM_ExecuteAndUndo_CurveCreate(benchmark::State& state) {
  ecs::Registry reg;
  Document doc(reg);
  Editor editor(doc);
  const json params = {{"points", {{0, 0, 0}, {100, 50, 0}, {200, 0, 30}, {300, 20, 10}}}};
  for (auto _ : state) {
    auto r = editor.execute("curve.create", params);
    benchmark::DoNotOptimize(r);
    (void)editor.undo();
  }
}
BENCHMARK(BM_ExecuteAndUndo_CurveCreate)->Unit(benchmark::kMicrosecond);

void BM_Execute_StrokeDraw200Samples(benchmark::State& state) {
  ecs::Registry reg;
  Document doc(reg);
  Editor editor(doc);
  json samples = json::array();
  for (int k = 0; k < 200; ++k) samples.push_back({k / 120.0, 2.0 * k, 30.0 * std::sin(0.05 * k), 0.0});
  const json params = {{"samples", samples}};
  for (auto _ : state) {
    auto r = editor.execute("stroke.draw", params);
    benchmark::DoNotOptimize(r);
    state.PauseTiming();
    (void)editor.undo();
    state.ResumeTiming();
  }
}
BENCHMARK(BM_Execute_StrokeDraw200Samples)->Unit(benchmark::kMicrosecond);

void BM_Undo_StrokeDraw200Samples(benchmark::State& state) {
  ecs::Registry reg;
  Document doc(reg);
  Editor editor(doc);
  json samples = json::array();
  for (int k = 0; k < 200; ++k) samples.push_back({k / 120.0, 2.0 * k, 30.0 * std::sin(0.05 * k), 0.0});
  (void)editor.execute("stroke.draw", {{"samples", samples}});
  for (auto _ : state) {
    (void)editor.undo();
    state.PauseTiming();
    (void)editor.redo();
    state.ResumeTiming();
  }
}
BENCHMARK(BM_Undo_StrokeDraw200Samples)->Unit(benchmark::kMicrosecond);

// The ribbon tool's live preview, rebuilt every frame while drawing: the cage
// of the samples so far and its OpenSubdiv limit surface, tessellated as the
// preview does (4 per face up to 64 samples, 2 beyond).
void BM_LiveRibbonPreview(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::vector<PenSample> samples;
  std::vector<double> widths;
  for (int i = 0; i < n; ++i) {
    samples.push_back({i / 120.0, {100.0, -200.0 + 4.0 * i, 20.0 * std::sin(0.05 * i)}, glm::dquat(1, 0, 0, 0)});
    widths.push_back(10.0 + 20.0 * std::sin(0.03 * i) * std::sin(0.03 * i));
  }
  for (auto _ : state) {
    auto sub = geom::SubdivisionSurface::create(geom::grid_cage(2, n, ribbon_cage(samples, widths)));
    auto mesh = sub->tessellate(n > 64 ? 2 : 4);
    benchmark::DoNotOptimize(mesh);
  }
}
BENCHMARK(BM_LiveRibbonPreview)->Arg(30)->Arg(60)->Arg(120)->Arg(240)->Unit(benchmark::kMicrosecond);

// --- a designer's day (issue 16) ---------------------------------------------
//
// Built once (the first BM_Day_ to run) and kept: the read-only figures
// (size, open, peak memory, autosave) come first, then the ones that execute
// on it, each of which leaves the document's content as it found it.

std::string day_path(const std::string& what) {
  return (std::filesystem::temp_directory_path() / ("bench_day_" + std::to_string(::getpid()) + "_" + what)).string();
}

struct DayFixture {
  ecs::Registry reg;
  Document doc{reg};
  Editor editor{doc};
  bench::DayCounts counts;
  double build_s = 0.0;
  std::string file = day_path("document.ssk");  // the day, saved with its history
  std::string journal_file = day_path("document.ssk.journal");
  std::optional<Journal> journal;
  std::string db_file = day_path("database.ssk");        // the day as an .ssk database (read-only figures)
  std::string live_db_file = day_path("live.ssk");       // the database the editor writes into (Arg 2)
  double db_write_s = 0.0;
  std::unique_ptr<store::DocumentStore> live;

  DayFixture() {
    const auto t0 = std::chrono::steady_clock::now();
    bench::make_day_document(editor);
    build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    counts = bench::count_day(doc, editor.history());
    if (!save_document(file, doc, editor.history(), {.backups = 0}))
      std::fprintf(stderr, "could not save %s\n", file.c_str());
    const auto t1 = std::chrono::steady_clock::now();
    if (Status s = write_database(db_file, doc, editor.history()); !s)
      std::fprintf(stderr, "could not write %s: %s\n", db_file.c_str(), s.error().message.c_str());
    db_write_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  }
  ~DayFixture() {
    editor.set_observer(nullptr);
    journal.reset();
    live.reset();
    std::error_code ec;
    for (const std::string& f : {file, journal_file, db_file, live_db_file, live_db_file + "-wal", live_db_file + "-shm"})
      std::filesystem::remove(f, ec);
  }
  // The sink a benchmark's Arg names: 0 none, 1 the journal (today's run), 2 the database.
  void attach(std::int64_t sink) {
    if (sink == 1) attach_journal();
    if (sink == 2) attach_database();
    if (sink == 0) editor.set_observer(nullptr);
  }
  // The database, as a session has it after opening the document (written once).
  store::DocumentStore& attach_database() {
    if (!live) {
      std::error_code ec;
      for (const char* s : {"", "-wal", "-shm"}) std::filesystem::remove(live_db_file + s, ec);
      auto st = store::DocumentStore::create(live_db_file, doc, editor.history());
      if (!st) std::fprintf(stderr, "database: %s\n", st.error().message.c_str());
      live = std::move(*st);
    }
    editor.set_observer(live.get());
    return *live;
  }
  std::string sink_error() const {
    if (journal && !journal->error().empty()) return journal->error();
    if (live && !live->error().empty()) return live->error();
    return {};
  }
  // The journal, as a session has it after opening the document (started once).
  Journal& attach_journal() {
    if (!journal) {
      auto j = Journal::start(journal_file, doc, editor.history());
      if (!j) std::fprintf(stderr, "journal: %s\n", j.error().message.c_str());
      journal.emplace(std::move(*j));
    }
    editor.set_observer(&*journal);
    return *journal;
  }
};

DayFixture& day() {
  static DayFixture fixture;
  return fixture;
}

void day_counters(benchmark::State& state) {
  const DayFixture& d = day();
  state.counters["strokes"] = static_cast<double>(d.counts.strokes);
  state.counters["surfaces"] = static_cast<double>(d.counts.surfaces);
  state.counters["curves"] = static_cast<double>(d.counts.curves);
  state.counters["samples"] = static_cast<double>(d.counts.samples);
  state.counters["history_nodes"] = static_cast<double>(d.counts.history_nodes);
  state.counters["alternatives"] = static_cast<double>(d.counts.branch_tips);
  state.counters["drags"] = static_cast<double>(d.counts.merged_nodes);
  state.counters["build_s"] = d.build_s;
}

double file_mb(const std::string& path) { return static_cast<double>(std::filesystem::file_size(path)) / 1e6; }

// The file's size, and what the history adds: the same document saved with an empty History.
void BM_Day_FileSize(benchmark::State& state) {
  DayFixture& d = day();
  const std::string bare = day_path("no_history.ssk");
  for (auto _ : state)
    if (!save_document(bare, d.doc, History(), {.backups = 0})) state.SkipWithError("save failed");
  const double full = file_mb(d.file), without = file_mb(bare);
  std::filesystem::remove(bare);
  state.counters["file_MB"] = full;
  state.counters["database_MB"] = file_mb(d.db_file);
  state.counters["database_write_s"] = d.db_write_s;
  state.counters["without_history_MB"] = without;
  state.counters["history_share_pct"] = 100.0 * (full - without) / full;
  day_counters(state);
  char hash[40];
  std::snprintf(hash, sizeof hash, "document hash %016llx", static_cast<unsigned long long>(d.counts.document_hash));
  state.SetLabel(hash);  // the same on every run: the day is deterministic
}
BENCHMARK(BM_Day_FileSize)->Iterations(1)->Unit(benchmark::kMillisecond);

// Opening a file of the day with load_document (read, decode, check, rebuild the ECS and the history).
void open_day(benchmark::State& state, const std::string& path) {
  for (auto _ : state) {
    auto reg = std::make_unique<ecs::Registry>();
    auto doc = std::make_unique<Document>(*reg);
    auto history = std::make_unique<History>();
    if (!load_document(path, *doc, *history)) state.SkipWithError("load failed");
    benchmark::DoNotOptimize(doc->size());
    state.PauseTiming();  // closing is not opening
    history.reset();
    doc.reset();
    reg.reset();
    state.ResumeTiming();
  }
  state.counters["file_MB"] = file_mb(path);
  // Not timed: what was opened is the day, document and whole history (every
  // state the database reads only when used, read here).
  DayFixture& d = day();
  ecs::Registry reg;
  Document doc(reg);
  History history;
  if (!load_document(path, doc, history) || doc.hash() != d.doc.hash() ||
      history.to_json() != d.editor.history().to_json())
    state.SkipWithError("the opened document or history differs from the day's");
}

// The version 1 JSON file (parse, check, rebuild).
void BM_Day_Open(benchmark::State& state) { open_day(state, day().file); }
BENCHMARK(BM_Day_Open)->Unit(benchmark::kMillisecond);

// The .ssk database: the current objects read and built (their arrays straight from the packed
// values), the history's states and parameters left in the file until used.
void BM_Day_OpenDatabase(benchmark::State& state) { open_day(state, day().db_file); }
BENCHMARK(BM_Day_OpenDatabase)->Unit(benchmark::kMillisecond);

// Of which reading and parsing the file's JSON (core::parse_json_text), before any object is built.
void BM_Day_OpenParseOnly(benchmark::State& state) {
  const std::string& path = day().file;
  for (auto _ : state) {
    std::ifstream in(path, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    auto parsed = core::parse_json_text(text, path);
    if (!parsed) state.SkipWithError("parse failed");
    benchmark::DoNotOptimize(parsed);
    state.PauseTiming();
    parsed = make_error("freed");
    state.ResumeTiming();
  }
}
BENCHMARK(BM_Day_OpenParseOnly)->Unit(benchmark::kMillisecond);

// The peak resident memory of a fresh process that opens the day: this
// program run again with kOpenChildFlag (see main()). The child reports its
// VmHWM (/proc/self/status), not getrusage's ru_maxrss: ru_maxrss survives
// execve and a fork copies the parent's pages, so a child of this process
// (which holds the day already) would report this process's peak.
constexpr std::string_view kOpenChildFlag = "--spatial-day-open-child";

// "KEY:   123 kB" of /proc/self/status, in kB.
double proc_status_kb(const char* key) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(key, 0) == 0) return std::stod(line.substr(std::string_view(key).size() + 1));
  return -1.0;
}

int open_child(const char* path) {
  const double before_kb = proc_status_kb("VmRSS");
  ecs::Registry reg;
  Document doc(reg);
  History history;
  const auto t0 = std::chrono::steady_clock::now();
  auto r = load_document(path, doc, history);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (!r) {
    std::fprintf(stderr, "%s\n", r.error().message.c_str());
    return 1;
  }
  std::printf("%f %f %f %zu\n", proc_status_kb("VmHWM"), before_kb, ms, doc.size());
  std::fflush(stdout);
  std::_Exit(0);  // the peak is taken; tearing the document down is not part of it
}

// Opens `path` in a fresh process (open_child): its peak and starting
// resident memory (kB) and the open's time (ms); false if it failed.
struct ChildOpen {
  double hwm_kb = 0, before_kb = 0, ms = 0;
};
std::optional<ChildOpen> open_in_child(const std::string& path) {
  int fds[2];
  if (::pipe(fds) != 0) return std::nullopt;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  std::string exe = "/proc/self/exe", flag(kOpenChildFlag), file = path;
  char* argv[] = {exe.data(), flag.data(), file.data(), nullptr};
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[1]);
  std::string out;
  char buf[256];
  for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) > 0;) out.append(buf, static_cast<std::size_t>(n));
  ::close(fds[0]);
  int status = 0;
  if (spawned == 0) ::waitpid(pid, &status, 0);
  ChildOpen c;
  std::size_t objects = 0;
  if (spawned != 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0 ||
      std::sscanf(out.c_str(), "%lf %lf %lf %zu", &c.hwm_kb, &c.before_kb, &c.ms, &objects) != 4)
    return std::nullopt;
  return c;
}

void BM_Day_OpenPeakResident(benchmark::State& state) {
  const std::string& path = state.range(0) == 0 ? day().file : day().db_file;
  ChildOpen c;
  for (auto _ : state) {
    auto opened = open_in_child(path);
    if (!opened) {
      state.SkipWithError("the child could not open the day");
      break;
    }
    c = *opened;
  }
  state.counters["peak_resident_MB"] = c.hwm_kb * 1024.0 / 1e6;
  state.counters["resident_before_open_MB"] = c.before_kb * 1024.0 / 1e6;
  state.counters["child_open_ms"] = c.ms;
}
BENCHMARK(BM_Day_OpenPeakResident)->ArgName("database")->Arg(0)->Arg(1)->Iterations(1)->Unit(benchmark::kMillisecond);

// An autosave as `run` makes it: save_document with the default 3 backups
// (write FILE.tmp, fsync, shift the .bak files, rename, fsync the folder).
void BM_Day_Autosave(benchmark::State& state) {
  DayFixture& d = day();
  const std::string path = day_path("autosave.ssk");
  for (auto _ : state)
    if (!save_document(path, d.doc, d.editor.history())) state.SkipWithError("save failed");
  state.counters["file_MB"] = file_mb(path);
  std::error_code ec;
  for (const char* suffix : {"", ".bak1", ".bak2", ".bak3", ".tmp"}) std::filesystem::remove(path + suffix, ec);
}
BENCHMARK(BM_Day_Autosave)->Unit(benchmark::kMillisecond);

// The rest of `run`'s autosave: a fresh journal for the saved state
// (Journal::start: the document's canonical hash, the header, fdatasync).
void BM_Day_JournalRestart(benchmark::State& state) {
  DayFixture& d = day();
  const std::string path = day_path("restart.journal");
  for (auto _ : state) {
    auto j = Journal::start(path, d.doc, d.editor.history());
    if (!j) state.SkipWithError("journal failed");
    benchmark::DoNotOptimize(j);
  }
  std::filesystem::remove(path);
}
BENCHMARK(BM_Day_JournalRestart)->Unit(benchmark::kMillisecond);

// stroke.draw of one of the day's strokes (200 samples), committed on the frame
// thread: Editor::execute with the journal attached (Arg 1: the record written
// and fdatasync'ed before execute returns) or without (Arg 0). Each stroke is
// undone, outside the timing.
void BM_Day_StrokeDraw(benchmark::State& state) {
  DayFixture& d = day();
  d.attach(state.range(0));
  std::vector<json> strokes;
  for (std::uint64_t k = 0; k < 16; ++k) strokes.push_back(bench::make_day_stroke(1000 + k, 200, 30000.0 + 10.0 * k));
  std::size_t k = 0;
  for (auto _ : state) {
    auto r = d.editor.execute("stroke.draw", strokes[k++ % strokes.size()]);
    if (!r) state.SkipWithError(r.error().message.c_str());
    benchmark::DoNotOptimize(r);
    state.PauseTiming();
    (void)d.editor.undo();
    state.ResumeTiming();
  }
  d.editor.set_observer(nullptr);
  if (const std::string e = d.sink_error(); !e.empty()) state.SkipWithError(e.c_str());
}
// Arg (sink): 0 none, 1 the journal (today's run), 2 the .ssk database.
BENCHMARK(BM_Day_StrokeDraw)->ArgName("sink")->Arg(1)->Arg(0)->Arg(2)->Unit(benchmark::kMicrosecond);

// One frame of a point drag on the day, at the wall's 60 Hz: one execute with
// the drag's merge key (the frame's edit merges into the drag's undo step) and
// the frame's time, then the store's tick, with the journal attached (Arg 1),
// the database (Arg 2) or neither (Arg 0). The database writes a drag's frames
// at most every store::kDragWriteIntervalS (document_store.h): the mean is the
// cost per frame, max_frame_us the dearest frame (one that writes). The drag is
// undone at the end.
void day_drag(benchmark::State& state, const char* command, json params, geom::Vec3 at) {
  DayFixture& d = day();
  d.attach(state.range(0));
  static int drags = 0;
  const std::string key = "bench-drag-" + std::to_string(drags++);
  static double clock_s = 0.0;  // frame times, on across the benchmark's runs
  std::int64_t frame = 0;
  double max_us = 0.0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const double u = static_cast<double>(frame++ % 60) / 60.0;
    params["position"] = {at.x + 30.0 * u, at.y - 10.0 * u, at.z + 20.0 * u};
    clock_s += 1.0 / 60.0;
    auto r = d.editor.execute(command, params, key, clock_s);
    if (!r) state.SkipWithError(r.error().message.c_str());
    if (state.range(0) == 2) d.live->tick(clock_s);
    benchmark::DoNotOptimize(r);
    max_us = std::max(max_us, std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
  }
  state.counters["max_frame_us"] = max_us;
  (void)d.editor.undo();
  d.editor.set_observer(nullptr);
  if (const std::string e = d.sink_error(); !e.empty()) state.SkipWithError(e.c_str());
}

// A passage point of one of the day's curves (curve.move_point: the curve re-interpolated).
void BM_Day_DragFrame_CurvePoint(benchmark::State& state) {
  DayFixture& d = day();
  ObjectId curve = 0;
  for (ObjectId id : d.doc.ids())
    if (d.reg.has<Curve>(d.doc.entity(id))) curve = id;  // the last one made
  const Curve& c = d.reg.get<Curve>(d.doc.entity(curve));
  const std::size_t index = c.passage.size() / 2;
  day_drag(state, "curve.move_point", {{"curve", curve}, {"index", index}}, c.passage[index]);
}
BENCHMARK(BM_Day_DragFrame_CurvePoint)->ArgName("sink")->Arg(1)->Arg(0)->Arg(2)->Unit(benchmark::kMicrosecond);

// A control point of the day's largest surface (surface.move_point).
void BM_Day_DragFrame_SurfaceControlPoint(benchmark::State& state) {
  DayFixture& d = day();
  ObjectId surface = 0;  // the one with the most control points
  std::size_t most = 0;
  for (ObjectId id : d.doc.ids())
    if (const Surface* s = d.reg.try_get<Surface>(d.doc.entity(id)); s && s->surface.points.size() > most) {
      surface = id;
      most = s->surface.points.size();
    }
  const geom::NurbsSurface& s = d.reg.get<Surface>(d.doc.entity(surface)).surface;
  const int i = s.count_u / 2, j = s.count_v / 2;
  day_drag(state, "surface.move_point", {{"surface", surface}, {"i", i}, {"j", j}},
           s.points[static_cast<std::size_t>(i * s.count_v + j)]);
  state.counters["control_points"] = static_cast<double>(s.points.size());
}
BENCHMARK(BM_Day_DragFrame_SurfaceControlPoint)->ArgName("sink")->Arg(1)->Arg(0)->Arg(2)->Unit(benchmark::kMicrosecond);

// Ten minutes at the wall on the day's document, the document side of each
// frame at 60 Hz with the database attached: every 3 s a stroke (200 samples,
// drawn over 1.7 s) is committed; every 10 s a curve's passage point is
// dragged for 1 s (60 frames, one undo step), every 20 s a surface's control
// point likewise; every 30 s an undo, and a redo 1/6 s later. Each frame's cost
// is what Editor::execute and DocumentStore::tick take on the frame thread
// (the command and its storage; frames without a command cost the tick).
// Counters: the dearest frame, the 99.9th percentile of frames with a
// command, and how many frames took more than 2 ms; and the syncer thread's
// syncs, checkpoints and the longest a commit waited for the disk.
// The store as the editor's observer, timed: what storage costs each frame.
struct TimedStore final : CommandObserver {
  store::DocumentStore& store;
  double spent_ms = 0.0;
  explicit TimedStore(store::DocumentStore& s) : store(s) {}
  template <class F>
  void timed(F&& f) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    spent_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  }
  void executed(const HistoryNode& node, bool merged) override { timed([&] { store.executed(node, merged); }); }
  void moved(NodeId current) override { timed([&] { store.moved(current); }); }
  void named(NodeId node, const std::string& name) override { timed([&] { store.named(node, name); }); }
};

void BM_Day_TenMinutesOfEditing(benchmark::State& state) {
  DayFixture& d = day();
  d.attach(2);
  TimedStore timed(*d.live);
  d.editor.set_observer(&timed);
  (void)d.live->wait_durable();
  d.live->reset_durability_max_lag();
  const store::WalSyncer::Stats durable_before = d.live->durability();
  std::size_t storage_over_2ms = 0;
  double storage_worst_ms = 0.0;
  ObjectId curve = 0, surface = 0;
  for (ObjectId id : d.doc.ids()) {
    const ecs::Entity e = d.doc.entity(id);
    if (d.reg.has<Curve>(e)) curve = id;
    if (const Surface* s = d.reg.try_get<Surface>(e); s && s->surface.count_u >= 3 && s->surface.count_v >= 3)
      surface = id;
  }
  std::vector<double> command_ms;
  double worst_ms = 0.0;
  std::size_t over_2ms = 0, frames = 0, commands = 0;
  std::map<std::string, std::size_t> over_by_kind;  // which frames: stroke, drag, undo/redo, tick
  const bool paced = state.range(0) != 0;
  const int kFrames = paced ? 60 * 60 : 10 * 60 * 60;
  static double t0 = 100000.0;  // after the day's own times (and the previous run's)
  for (auto _ : state) {
    int drags = 0;
    const auto begin = std::chrono::steady_clock::now();
    for (int f = 0; f < kFrames; ++f) {
      const double t = t0 + f / 60.0;
      if (paced)  // the wall's rate: the frame starts at its time, as in a run
        std::this_thread::sleep_until(begin + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                  std::chrono::duration<double>(f / 60.0)));
      const auto start = std::chrono::steady_clock::now();
      timed.spent_ms = 0.0;
      Result<Editor::Executed> r = Editor::Executed{};
      bool command = true;
      const char* kind = "tick";
      if (f % 180 == 100) {
        kind = "stroke";
        r = d.editor.execute("stroke.draw", bench::make_day_stroke(50000 + static_cast<std::uint64_t>(f), 200, t), {},
                             t);
      } else if (f % 600 >= 300 && f % 600 < 360 && curve != 0) {
        const Curve& c = d.reg.get<Curve>(d.doc.entity(curve));
        const geom::Vec3 p = c.passage[1] + geom::Vec3(0.2, 0.1, 0.0);
        if (f % 600 == 300) ++drags;
        kind = f % 600 == 300 ? "drag_first_frame" : "drag_frame";
        r = d.editor.execute("curve.move_point", {{"curve", curve}, {"index", 1}, {"position", {p.x, p.y, p.z}}},
                             "ten-minutes-curve-" + std::to_string(drags), t);
      } else if (f % 1200 >= 900 && f % 1200 < 960 && surface != 0) {
        const geom::NurbsSurface& s = d.reg.get<Surface>(d.doc.entity(surface)).surface;
        const geom::Vec3 p = s.points[static_cast<std::size_t>(1 * s.count_v + 1)] + geom::Vec3(0.0, 0.0, 0.1);
        if (f % 1200 == 900) ++drags;
        kind = f % 1200 == 900 ? "drag_first_frame" : "drag_frame";
        r = d.editor.execute("surface.move_point",
                             {{"surface", surface}, {"i", 1}, {"j", 1}, {"position", {p.x, p.y, p.z}}},
                             "ten-minutes-surface-" + std::to_string(drags), t);
      } else if (f % 1800 == 1700) {
        kind = "undo_redo";
        r = d.editor.undo() ? Result<Editor::Executed>(Editor::Executed{}) : make_error("undo failed");
      } else if (f % 1800 == 1710) {
        kind = "undo_redo";
        r = d.editor.redo() ? Result<Editor::Executed>(Editor::Executed{}) : make_error("redo failed");
      } else {
        command = false;
      }
      timed.timed([&] { d.live->tick(t); });
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      storage_worst_ms = std::max(storage_worst_ms, timed.spent_ms);
      if (timed.spent_ms > 2.0) ++storage_over_2ms;
      if (!r) state.SkipWithError(r.error().message.c_str());
      ++frames;
      worst_ms = std::max(worst_ms, ms);
      if (ms > 2.0) ++over_2ms, ++over_by_kind[kind];
      if (command) command_ms.push_back(ms), ++commands;
    }
    t0 += kFrames / 60.0 + 1.0;
  }
  std::sort(command_ms.begin(), command_ms.end());
  auto pct = [&](double q) { return command_ms.empty() ? 0.0 : command_ms[std::size_t(q * double(command_ms.size() - 1))]; };
  state.counters["frames"] = static_cast<double>(frames);
  state.counters["frames_with_a_command"] = static_cast<double>(commands);
  state.counters["worst_frame_ms"] = worst_ms;
  state.counters["command_p50_ms"] = pct(0.5);
  state.counters["command_p999_ms"] = pct(0.999);
  state.counters["frames_over_2ms"] = static_cast<double>(over_2ms);
  for (const auto& [kind, n] : over_by_kind) state.counters["over_2ms_" + kind] = static_cast<double>(n);
  // The syncer thread (wal_syncer.h): how long a commit waited for the disk, at most.
  if (Status w = d.live->wait_durable(); !w) state.SkipWithError(w.error().message.c_str());
  const store::WalSyncer::Stats durable = d.live->durability();
  state.counters["syncs"] = static_cast<double>(durable.syncs - durable_before.syncs);
  state.counters["checkpoints"] = static_cast<double>(durable.checkpoints - durable_before.checkpoints);
  state.counters["storage_over_2ms"] = static_cast<double>(storage_over_2ms);
  state.counters["storage_worst_ms"] = storage_worst_ms;
  state.counters["on_disk_within_ms"] = durable.max_lag_ms;
  d.editor.set_observer(nullptr);
  if (const std::string e = d.sink_error(); !e.empty()) state.SkipWithError(e.c_str());
}
// Arg paced:0 runs the ten minutes' 36,000 frames back to back (the storage
// of ten minutes in half a second: the syncer never idles); paced:1 runs one
// minute (3,600 frames) at the wall's 60 Hz, each frame starting at its time.
BENCHMARK(BM_Day_TenMinutesOfEditing)->ArgName("paced")->Arg(0)->Arg(1)->Iterations(1)->Unit(benchmark::kMillisecond);

// --- the studio: a second day, made differently (studio_document.h) ----------

struct StudioFixture {
  ecs::Registry reg;
  Document doc{reg};
  Editor editor{doc};
  bench::StudioCounts counts;
  double build_s = 0.0, write_s = 0.0;
  std::string file = day_path("studio.ssk"), live_file = day_path("studio_live.ssk");
  std::unique_ptr<store::DocumentStore> live;
  StudioFixture() {
    const auto t0 = std::chrono::steady_clock::now();
    bench::make_studio_document(editor);
    build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    counts = bench::count_studio(doc, editor.history());
    const auto t1 = std::chrono::steady_clock::now();
    if (Status s = write_database(file, doc, editor.history()); !s)
      std::fprintf(stderr, "could not write %s: %s\n", file.c_str(), s.error().message.c_str());
    write_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  }
  ~StudioFixture() {
    editor.set_observer(nullptr);
    live.reset();
    std::error_code ec;
    for (const std::string& f : {file, live_file, live_file + "-wal", live_file + "-shm"}) std::filesystem::remove(f, ec);
  }
  store::DocumentStore& attach() {
    if (!live) {
      std::error_code ec;
      for (const char* s : {"", "-wal", "-shm"}) std::filesystem::remove(live_file + s, ec);
      auto st = store::DocumentStore::create(live_file, doc, editor.history());
      if (!st) std::fprintf(stderr, "database: %s\n", st.error().message.c_str());
      live = std::move(*st);
    }
    editor.set_observer(live.get());
    return *live;
  }
};
StudioFixture& studio() {
  static StudioFixture s;
  return s;
}

void BM_Studio_FileSize(benchmark::State& state) {
  StudioFixture& s = studio();
  for (auto _ : state) benchmark::DoNotOptimize(file_mb(s.file));
  const bench::StudioCounts& c = s.counts;
  state.counters["database_MB"] = file_mb(s.file);
  state.counters["objects"] = static_cast<double>(s.doc.size());
  state.counters["strokes"] = static_cast<double>(c.strokes);
  state.counters["ribbons"] = static_cast<double>(c.ribbons);
  state.counters["curves"] = static_cast<double>(c.curves);
  state.counters["surfaces"] = static_cast<double>(c.surfaces);
  state.counters["mirror_twins"] = static_cast<double>(c.twins);
  state.counters["samples"] = static_cast<double>(c.samples);
  state.counters["history_nodes"] = static_cast<double>(c.history_nodes);
  state.counters["largest_surface_points"] = static_cast<double>(c.largest_surface_points);
  state.counters["build_s"] = s.build_s;
  state.counters["database_write_s"] = s.write_s;
}
BENCHMARK(BM_Studio_FileSize)->Iterations(1)->Unit(benchmark::kMillisecond);

void BM_Studio_OpenDatabase(benchmark::State& state) {
  StudioFixture& s = studio();
  for (auto _ : state) {
    auto reg = std::make_unique<ecs::Registry>();
    auto doc = std::make_unique<Document>(*reg);
    auto history = std::make_unique<History>();
    if (!load_document(s.file, *doc, *history)) state.SkipWithError("the studio could not be opened");
    benchmark::DoNotOptimize(doc->size());
    state.PauseTiming();
    history.reset();
    doc.reset();
    reg.reset();
    state.ResumeTiming();
  }
  ecs::Registry reg;
  Document doc(reg);
  History history;
  if (!load_document(s.file, doc, history) || doc.hash() != s.doc.hash() ||
      history.to_json() != s.editor.history().to_json())
    state.SkipWithError("the opened studio document or history differs");
}
BENCHMARK(BM_Studio_OpenDatabase)->Unit(benchmark::kMillisecond);

void BM_Studio_OpenPeakResident(benchmark::State& state) {
  ChildOpen c;
  for (auto _ : state) {
    auto opened = open_in_child(studio().file);
    if (!opened) {
      state.SkipWithError("the child could not open the studio");
      break;
    }
    c = *opened;
  }
  state.counters["peak_resident_MB"] = c.hwm_kb * 1024.0 / 1e6;
  state.counters["child_open_ms"] = c.ms;
}
BENCHMARK(BM_Studio_OpenPeakResident)->Iterations(1)->Unit(benchmark::kMillisecond);

// stroke.draw (200 samples) and a drag frame of the largest surface's middle
// control point, with the database attached, as on the day.
void BM_Studio_StrokeDraw(benchmark::State& state) {
  StudioFixture& s = studio();
  s.attach();
  std::vector<json> strokes;
  for (std::uint64_t k = 0; k < 16; ++k) strokes.push_back(bench::make_day_stroke(7000 + k, 200, 90000.0 + 10.0 * k));
  std::size_t k = 0;
  for (auto _ : state) {
    auto r = s.editor.execute("stroke.draw", strokes[k++ % strokes.size()]);
    if (!r) state.SkipWithError(r.error().message.c_str());
    state.PauseTiming();
    (void)s.editor.undo();
    state.ResumeTiming();
  }
  s.editor.set_observer(nullptr);
}
BENCHMARK(BM_Studio_StrokeDraw)->Unit(benchmark::kMicrosecond);

void BM_Studio_DragFrame_LargestSurface(benchmark::State& state) {
  StudioFixture& s = studio();
  store::DocumentStore& live = s.attach();
  ObjectId surface = 0;
  std::size_t most = 0;
  const bool twinned = state.range(0) != 0;  // the largest with a mirror twin, or without
  for (ObjectId id : s.doc.ids())
    if (const Surface* f = s.reg.try_get<Surface>(s.doc.entity(id));
        f && f->surface.points.size() > most && s.reg.has<MirrorTwin>(s.doc.entity(id)) == twinned)
      surface = id, most = f->surface.points.size();
  const geom::NurbsSurface& ns = s.reg.get<Surface>(s.doc.entity(surface)).surface;
  const int i = ns.count_u / 2, j = ns.count_v / 2;
  const geom::Vec3 at = ns.points[static_cast<std::size_t>(i * ns.count_v + j)];
  static double clock_s = 200000.0;
  std::int64_t frame = 0;
  double max_us = 0.0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const double u = static_cast<double>(frame++ % 60) / 60.0;
    clock_s += 1.0 / 60.0;
    auto r = s.editor.execute("surface.move_point",
                              {{"surface", surface}, {"i", i}, {"j", j}, {"position", {at.x + 30 * u, at.y, at.z}}},
                              "studio-bench-drag", clock_s);
    if (!r) state.SkipWithError(r.error().message.c_str());
    live.tick(clock_s);
    max_us = std::max(max_us, std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
  }
  state.counters["control_points"] = static_cast<double>(most);
  state.counters["max_frame_us"] = max_us;
  (void)s.editor.undo();
  s.editor.set_observer(nullptr);
}
BENCHMARK(BM_Studio_DragFrame_LargestSurface)->ArgName("twinned")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace

// benchmark_main's main, with the child that BM_Day_OpenPeakResident runs.
int main(int argc, char** argv) {
  if (argc == 3 && std::string_view(argv[1]) == kOpenChildFlag) return open_child(argv[2]);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
