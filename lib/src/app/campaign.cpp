// `terramech campaign`: mobility statistics over many generated sites, vehicles and soils.

#include "terramech/app/campaign.hpp"

#include <algorithm>
#include <atomic>
#include <charconv>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <fstream>
#include <limits>
#include <mutex>
#include <numbers>
#include <sstream>
#include <thread>

#include "../io/yaml_fields.hpp"
#include "terramech/app/drive.hpp"
#include "terramech/app/face.hpp"
#include "terramech/app/route.hpp"
#include "terramech/app/run_files.hpp"
#include "terramech/app/warnings.hpp"
#include "terramech/error.hpp"
#include "terramech/io/format.hpp"
#include "terramech/io/html_page.hpp"
#include "terramech/io/svg_plot.hpp"
#include "terramech/io/text_table.hpp"
#include "terramech/numerics/random.hpp"
#include "terramech/performance/evaluation_document.hpp"

namespace terramech::app {
namespace {

// The logical name of a YAML key: `crater-min` and `crater_min` alike.
std::string logical(std::string key) {
  std::replace(key.begin(), key.end(), '-', '_');
  return key;
}

// Sets the inputs of `table` from the keys of mapping `node` (read through `f`), except those
// in `skip`; a key the table lacks is left for f.finish() to report with the nearest name.
void fill_fields(detail::Fields& f, const YAML::Node& node, const Fields& table,
                 const std::vector<std::string>& skip) {
  if (!node.IsMap()) return;
  for (const auto& item : node) {
    const std::string key = item.first.as<std::string>();
    if (std::find(skip.begin(), skip.end(), key) != skip.end()) continue;
    const Field* field = find_field(table, logical(key));
    if (field == nullptr || field->name.empty() ||
        std::isupper(static_cast<unsigned char>(field->name[0])) || field->name == "soil_dir") {
      continue;
    }
    if (auto* text = std::get_if<std::string*>(&field->target)) {
      **text = f.string(key);
    } else if (auto* flag = std::get_if<bool*>(&field->target)) {
      const std::string v = f.string(key);
      f.require(v == "true" || v == "false", key, "true or false", "\"" + v + "\"");
      **flag = v == "true";
    } else if (auto* number = std::get_if<double*>(&field->target)) {
      const std::string v = f.string(key);
      double x = 0.0;
      const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
      f.require(ec == std::errc() && end == v.data() + v.size() && std::isfinite(x), key,
                "a number", "\"" + v + "\"");
      **number = x;
    } else {
      f.fail(key, "takes one value in a campaign file");
    }
  }
}

// The option names of `table` (its lower-case fields), as a campaign file's keys.
std::vector<std::string> keys_of(const Fields& table) {
  std::vector<std::string> out;
  for (const Field& f : table)
    if (!f.name.empty() && !std::isupper(static_cast<unsigned char>(f.name[0])))
      out.emplace_back(f.name);
  return out;
}

// A point `[X, Y]` (lengths) or "X,Y" as the commands take it.
std::string point(detail::Fields& f, const std::string& key) {
  const YAML::Node n = f.node(key);
  if (n.IsScalar()) return n.Scalar();
  if (!n.IsSequence() || n.size() != 2 || !n[0].IsScalar() || !n[1].IsScalar()) {
    f.fail(key, "must be a point [X, Y] (lengths, e.g. [5 m, 5 m]), got " + detail::given(n));
  }
  return n[0].Scalar() + "," + n[1].Scalar();
}

// The ids of a list of vehicles or soils.
std::vector<std::string> names(detail::Fields& f, const std::string& key) {
  const YAML::Node n = f.node(key);
  if (n.IsScalar()) return {n.Scalar()};
  if (!n.IsSequence() || n.size() == 0) {
    f.fail(key, "must be a list of ids or files, got " + detail::given(n));
  }
  std::vector<std::string> out;
  for (const auto& item : n) {
    if (!item.IsScalar()) f.fail(key, "must be a list of ids or files, got " + detail::given(item));
    out.push_back(item.Scalar());
  }
  return out;
}

Campaign campaign_from(const YAML::Node& root, const std::string& origin,
                       const std::filesystem::path& base, const std::string& vehicle_dir,
                       const std::string& soil_dir) {
  if (!root.IsMap()) {
    throw InputError(origin + ": a campaign file is a mapping (id, sites, vehicles, soils, task)");
  }
  detail::Fields f(root, origin, "");
  Campaign c;
  c.origin = origin;
  c.vehicle_dir = vehicle_dir;
  c.soil_dir = soil_dir;
  c.id = f.string("id");
  SiteOptions site_model;  // the site model's options, checked once (the seed aside)
  std::string map_name;    // sites.soil_map as the file gives it
  {
    detail::Fields s = f.section("sites");
    const int count = s.integer("count");
    s.require(count >= 1 && count <= 1'000'000, "count", "a whole number 1 to 1000000",
              std::to_string(count));
    c.sites = static_cast<std::size_t>(count);
    if (auto seed = s.optional_string("seed")) {
      std::uint64_t v = 0;
      const auto [end, ec] = std::from_chars(seed->data(), seed->data() + seed->size(), v);
      s.require(ec == std::errc() && end == seed->data() + seed->size(), "seed",
                "a whole number 0 to 2^64 - 1", "\"" + *seed + "\"");
      c.seed = v;
    }
    if (s.has("soil_map") && s.has("soil-map")) {
      s.fail("soil-map", "is sites.soil_map spelt again; give it once");
    }
    for (const char* key : {"soil_map", "soil-map"}) {
      if (!s.has(key)) continue;
      map_name = s.string(key);
      const std::filesystem::path rules(map_name);
      c.soil_map = (rules.is_relative() && !base.empty() ? base / rules : rules).string();
      c.site.soil_rules = c.soil_map;
    }
    c.site.soil_dir = soil_dir;
    fill_fields(s, root["sites"], fields(c.site), {"count", "seed", "soil_map", "soil-map"});
    std::vector<std::string> known = keys_of(fields(c.site));
    std::erase(known, "soil_dir");
    s.finish(known);
    try {
      SiteInputs probe = c.site;
      probe.seed = "1";
      site_model = site_options(probe);
    } catch (const InputError& e) {
      f.fail("sites", e.what());
    }
  }
  c.vehicles = names(f, "vehicles");
  for (std::string& v : c.vehicles) {
    try {
      v = find_vehicle_path(v, vehicle_dir, base).string();
    } catch (const InputError& e) {
      f.fail("vehicles", e.what());
    }
  }
  if (!c.soil_map.empty()) {
    // The sites' maps give the soils: one design per vehicle.
    if (f.has("soils")) {
      f.fail("soils", "sites.soil_map gives every site its soils; leave out one of the two");
    }
    c.soils = {"map:" + map_name};  // as the file gives it
  } else {
    c.soils = names(f, "soils");
  }
  for (std::string& s : c.soils) {
    if (!c.soil_map.empty()) break;
    try {
      (void)find_soil(s, soil_dir, base);
      // A relative path from the file's folder, as the vehicles'.
      const std::filesystem::path p(s);
      if (p.is_relative() && !base.empty() && std::filesystem::exists(base / p)) {
        s = (base / p).string();
      }
    } catch (const InputError& e) {
      f.fail("soils", e.what());
    }
  }
  {
    detail::Fields t = f.section("task");
    CampaignTask& task = c.task;
    task.route = t.has("route");
    if (task.route) {
      detail::Fields r = t.section("route");
      task.from = point(r, "from");
      task.to = point(r, "to");
      if (r.has("via")) {
        const YAML::Node via = r.node("via");
        if (!via.IsSequence()) r.fail("via", "must be a list of points [X, Y]");
        for (const auto& p : via) {
          if (!p.IsSequence() || p.size() != 2 || !p[0].IsScalar() || !p[1].IsScalar()) {
            r.fail("via", "must be a list of points [X, Y], got " + detail::given(p));
          }
          task.via.push_back(p[0].Scalar() + "," + p[1].Scalar());
        }
      }
      if (auto cost = r.optional_string("cost")) {
        r.require(*cost == "energy" || *cost == "time" || *cost == "distance", "cost",
                  "energy, time or distance", "\"" + *cost + "\"");
        task.cost = *cost;
      }
      if (auto snap = r.optional_string("snap")) task.snap = *snap;
      r.finish();
    }
    if (t.has("drive")) {
      const YAML::Node d = t.node("drive");
      if (d.IsScalar()) {
        t.require(d.Scalar() == "true" || d.Scalar() == "false", "drive",
                  "true, false or a mapping (from, heading, distance, dt, lookahead)",
                  detail::given(d));
        task.drive = d.Scalar() == "true";
      } else {
        detail::Fields dr = t.section("drive");
        if (auto dt = dr.optional_string("dt")) task.dt = *dt;
        if (task.route) {
          if (auto l = dr.optional_string("lookahead")) task.lookahead = *l;
        } else {
          task.from = point(dr, "from");
          task.distance = dr.string("distance");
          if (auto h = dr.optional_string("heading")) task.heading = *h;
        }
        dr.finish();
      }
    } else if (!task.route) {
      t.fail("route", "a task is a route (with or without a drive) or a drive: give one");
    }
    if (!task.route && !task.drive) t.fail("drive", "a task without a route must drive");
    // Every value parsed now, as the commands will parse it, and the points on the site: a bad
    // one is this file's error at its line, not the first task's.
    const double width = site_model.fbm.size_x, height = site_model.fbm.size_y;
    const auto check_value = [&](detail::Fields& where, const std::string& key,
                                 const std::string& text, QuantityKind kind, double lo, double hi,
                                 bool lo_inclusive) {
      if (text.empty()) return;
      try {
        (void)option_in_range(key, text, kind, lo, hi, lo_inclusive);
      } catch (const InputError& e) {
        where.fail(key, e.what());
      }
    };
    const auto check_point = [&](detail::Fields& where, const std::string& key,
                                 const std::string& text) {
      const std::size_t comma = text.find(',');
      if (comma == std::string::npos) {
        where.fail(key, "must be a point [X, Y] (lengths), got \"" + text + "\"");
      }
      check_value(where, key, text.substr(0, comma), QuantityKind::length, 0.0, width, true);
      check_value(where, key, text.substr(comma + 1), QuantityKind::length, 0.0, height, true);
    };
    if (task.route) {
      detail::Fields r = t.section("route");
      check_point(r, "from", task.from);
      check_point(r, "to", task.to);
      for (const std::string& v : task.via)
        check_point(r, "via", v);
      check_value(r, "snap", task.snap, QuantityKind::length, 0.0, 1e4, true);
    }
    if (t.has("drive") && !t.node("drive").IsScalar()) {
      detail::Fields dr = t.section("drive");
      check_value(dr, "dt", task.dt, QuantityKind::time, 0.0, 10.0, false);
      check_value(dr, "lookahead", task.lookahead, QuantityKind::length, 0.0, 1e3, false);
      if (!task.route) {
        check_point(dr, "from", task.from);
        check_value(dr, "distance", task.distance, QuantityKind::length, 0.0, 1e6, false);
        if (!task.heading.empty()) {
          try {
            (void)option_quantity("heading", task.heading, QuantityKind::angle);
          } catch (const InputError& e) {
            dr.fail("heading", e.what());
          }
        }
      }
    }
    if (!task.route && task.distance.empty()) {
      t.fail("drive", "without a route, the drive needs from, heading and distance");
    }
    t.finish();
  }
  if (root["settings"]) {
    detail::Fields s = f.section("settings");
    fill_fields(s, root["settings"], fields(c.evaluation), {});
    s.finish(keys_of(fields(c.evaluation)));
  }
  f.finish();
  return c;
}

// Row parts.
std::string number_text(double v) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, end) : std::string("nan");
}

std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (const char ch : s) {
    if (ch == '"') q += '"';
    q += ch == '\n' || ch == '\r' ? ' ' : ch;
  }
  return q + "\"";
}

std::vector<std::string> csv_cells(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t k = 0; k < line.size(); ++k) {
    const char ch = line[k];
    if (quoted) {
      if (ch == '"' && k + 1 < line.size() && line[k + 1] == '"') {
        out.back() += '"';
        ++k;
      } else if (ch == '"') {
        quoted = false;
      } else {
        out.back() += ch;
      }
    } else if (ch == '"') {
      quoted = true;
    } else if (ch == ',') {
      out.emplace_back();
    } else {
      out.back() += ch;
    }
  }
  return out;
}

constexpr const char* kHeader =
    "task,site_seed,vehicle,soil,status,reason,energy_J,time_s,distance_m,max_torque_N_m,"
    "max_slip,max_sinkage_m,planned_energy_J,detail";

}  // namespace

Campaign load_campaign(const std::filesystem::path& path, const std::string& vehicle_dir,
                       const std::string& soil_dir) {
  note_input(path);
  return campaign_from(detail::load_yaml_file(path), path.string(), path.parent_path(), vehicle_dir,
                       soil_dir);
}

Campaign campaign_from_text(std::string_view text, const std::string& origin,
                            const std::filesystem::path& base, const std::string& vehicle_dir,
                            const std::string& soil_dir) {
  return campaign_from(detail::load_yaml_text(text, origin), origin, base, vehicle_dir, soil_dir);
}

std::size_t task_count(const Campaign& c) {
  return c.sites * c.vehicles.size() * c.soils.size();
}

std::uint64_t site_seed(const Campaign& c, std::size_t site) {
  return TerrainRandom::splitmix64(c.seed ^
                                   TerrainRandom::splitmix64(static_cast<std::uint64_t>(site)));
}

Site campaign_site(const Campaign& c, std::size_t site) {
  SiteInputs inputs = c.site;
  inputs.seed = std::to_string(site_seed(c, site));
  return generate_site(site_options(inputs));
}

namespace {

// Task k on `site`; with `page`, the task's own page too (its drive page, or its route's when
// it drives no route).
CampaignRow run_task(const Campaign& c, std::size_t k, const Site& site, Document* page) {
  const std::size_t designs = c.vehicles.size() * c.soils.size();
  if (k >= task_count(c)) {
    throw InputError(c.origin + ": task " + std::to_string(k) + " is not one of the " +
                     std::to_string(task_count(c)) + " tasks (0 to " +
                     std::to_string(task_count(c) - 1) + ")");
  }
  const std::size_t site_index = k / designs;
  const std::string& vehicle = c.vehicles[(k / c.soils.size()) % c.vehicles.size()];
  const std::string& soil = c.soils[k % c.soils.size()];
  CampaignRow row;
  row.task = k;
  row.site_seed = site_seed(c, site_index);
  const std::string terrain =
      "site " + std::to_string(site_index) + " (seed " + std::to_string(row.site_seed) + ")";
  const CampaignTask& task = c.task;
  DriveInputs d;
  d.vehicle = vehicle;
  d.vehicle_dir = c.vehicle_dir;
  d.terrain = terrain;
  if (c.soil_map.empty()) {
    d.soil.soil = soil;
  } else {
    if (!site.soil_map) throw std::logic_error("a campaign site without its soil map");
    d.soil.map = site.soil_map;
  }
  d.soil.soil_dir = c.soil_dir;
  d.dt = task.dt;
  d.evaluation = c.evaluation;
  if (task.route) {
    RouteInputs r;
    r.vehicle = vehicle;
    r.vehicle_dir = c.vehicle_dir;
    r.terrain = terrain;
    r.dem = site.dem;
    r.soil = d.soil;
    r.from = task.from;
    r.to = task.to;
    r.via = task.via;
    r.cost = task.cost;
    r.snap = task.snap;
    r.rocks = site.rocks;
    r.evaluation = c.evaluation;
    RouteRun run = route(std::move(r));
    if (page != nullptr && (run.result.status != RouteStatus::found || !task.drive))
      *page = route_document(run, "html");
    row.vehicle = run.vehicle.id;
    row.soil = run.map.tables.empty() || !c.soil_map.empty() ? soil : run.map.tables.front().soil;
    const RouteResult& res = run.result;
    if (res.status != RouteStatus::found) {
      row.status = "no route";
      row.reason = res.blocked_by ? no_go_word(*res.blocked_by) : "no route";
      row.detail = res.reason;
      (void)take_warnings();
      return row;
    }
    row.planned_energy = res.energy;
    if (!task.drive) {
      row.status = "found";
      row.energy = res.energy;
      row.time = res.time;
      row.distance = res.length;
      (void)take_warnings();
      return row;
    }
    RoutePlan plan;
    for (const RoutePoint& p : res.path)
      plan.points.push_back({p.x, p.y});
    plan.energy = res.energy;
    plan.vehicle = run.vehicle.id;
    plan.evaluation = evaluation_json(run.vehicle, run.context.performance);
    d.route_plan = std::move(plan);
    d.lookahead = task.lookahead;
    d.dem = std::move(run.dem);
  } else {
    d.start = task.from;
    d.heading = task.heading;
    d.distance = task.distance;
    d.dem = site.dem;
  }
  const DriveRun run = drive(std::move(d));
  if (page != nullptr) *page = drive_document(run, "html");
  (void)take_warnings();
  const DriveResult& r = run.result;
  row.vehicle = run.vehicle.id;
  row.soil = run.map.soils.empty() || !c.soil_map.empty() ? soil : run.map.soils.front();
  row.status = drive_status_name(r.status);
  if (r.status != DriveStatus::arrived) {
    row.reason = r.stop && !r.stop->against.empty() ? r.stop->against : row.status;
    row.detail = r.reason;
  }
  row.energy = r.energy;
  row.time = r.duration;
  row.distance = r.distance;
  for (const double t : r.max_torque)
    row.max_torque = std::max(row.max_torque, std::abs(t));
  for (const DriveStep& s : r.steps) {
    for (const DriveWheel& w : s.wheels) {
      row.max_slip = std::max(row.max_slip, std::abs(w.slip));
      row.max_sinkage = std::max(row.max_sinkage, w.sinkage);
    }
  }
  return row;
}

}  // namespace

CampaignRow run_campaign_task(const Campaign& c, std::size_t k, const Site& site) {
  return run_task(c, k, site, nullptr);
}

Document campaign_task_page(const Campaign& c, std::size_t k) {
  Document page;
  const Site site =
      k < task_count(c) ? campaign_site(c, k / (c.vehicles.size() * c.soils.size())) : Site{};
  (void)run_task(c, k, site, &page);  // throws the range error for a task that is not one
  return page;
}

CampaignRow run_campaign_task(const Campaign& c, std::size_t k) {
  if (k >= task_count(c)) return run_campaign_task(c, k, Site{});  // throws the range error
  return run_campaign_task(c, k, campaign_site(c, k / (c.vehicles.size() * c.soils.size())));
}

void run_campaign(const Campaign& c, const std::vector<std::size_t>& tasks, unsigned threads,
                  const std::function<void(const CampaignRow&)>& done) {
  if (tasks.empty()) return;
  const std::size_t designs = c.vehicles.size() * c.soils.size();
  // Groups of consecutive tasks on one site: a thread generates the site once for its group.
  std::vector<std::pair<std::size_t, std::size_t>> groups;  // [begin, end) into tasks
  for (std::size_t b = 0; b < tasks.size();) {
    std::size_t e = b + 1;
    while (e < tasks.size() && tasks[e] / designs == tasks[b] / designs)
      ++e;
    groups.emplace_back(b, e);
    b = e;
  }
  if (threads == 0) threads = std::max(1U, std::thread::hardware_concurrency());
  threads = static_cast<unsigned>(std::min<std::size_t>(threads, groups.size()));
  struct Slot {
    bool ready = false;
    std::optional<CampaignRow> row;
    std::exception_ptr error;
  };
  std::vector<Slot> slots(tasks.size());
  std::mutex m;
  std::condition_variable cv;
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  const auto work = [&] {
    for (;;) {
      const std::size_t g = next++;
      if (g >= groups.size() || stop) return;
      const auto [b, e] = groups[g];
      std::optional<Site> site;
      for (std::size_t k = b; k < e && !stop; ++k) {
        Slot result;
        try {
          if (!site && tasks[k] < task_count(c)) site = campaign_site(c, tasks[k] / designs);
          result.row =
              site ? run_campaign_task(c, tasks[k], *site) : run_campaign_task(c, tasks[k]);
        } catch (...) {
          result.error = std::current_exception();
        }
        result.ready = true;
        {
          const std::lock_guard lock(m);
          slots[k] = std::move(result);
        }
        cv.notify_all();
      }
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t)
    pool.emplace_back(work);
  std::exception_ptr error;
  for (std::size_t k = 0; k < slots.size() && !error; ++k) {
    std::unique_lock lock(m);
    cv.wait(lock, [&] { return slots[k].ready; });
    if (slots[k].error) {
      error = slots[k].error;
      break;
    }
    const CampaignRow row = std::move(*slots[k].row);
    slots[k].row.reset();
    lock.unlock();
    try {
      done(row);
    } catch (...) {
      error = std::current_exception();
    }
  }
  stop = true;
  for (std::thread& t : pool)
    t.join();
  if (error) std::rethrow_exception(error);
}

std::vector<std::size_t> campaign_tasks(const Campaign& c, std::optional<std::size_t> only,
                                        const std::vector<CampaignRow>& done) {
  const std::size_t n = task_count(c);
  if (only) {
    if (*only >= n) {
      throw InputError(spelled("--only") + ": must be a task of the campaign, 0 to " +
                       std::to_string(n - 1) + ", got " + std::to_string(*only));
    }
    return {*only};
  }
  std::vector<bool> have(n, false);
  for (const CampaignRow& r : done)
    if (r.task < n) have[r.task] = true;
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < n; ++k)
    if (!have[k]) out.push_back(k);
  return out;
}

void check_campaign_csv(const std::filesystem::path& path, bool resume) {
  std::error_code ec;
  if (!resume && std::filesystem::exists(path, ec)) {
    throw InputError(spelled("--csv") + ": " + path.string() + " exists; give " +
                     spelled("--resume") + " to continue the campaign in it, or name another file");
  }
}

CampaignCsv::CampaignCsv(const Campaign& c, std::filesystem::path path, bool resume)
    : path_(std::move(path)) {
  check_campaign_csv(path_, resume);
  std::error_code ec;
  const bool exists = std::filesystem::exists(path_, ec);
  if (!exists) {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out << campaign_csv_header();
    out.flush();
    if (!out) throw InputError(spelled("--csv") + ": " + path_.string() + ": cannot be written");
    return;
  }
  // Resumed: the complete rows read and checked, the file cut after the last of them in place
  // (a rewrite interrupted in turn would lose them), a cut-short line dropped.
  std::string text;
  {
    std::ifstream in(path_, std::ios::binary);
    std::stringstream buffer;
    buffer << in.rdbuf();
    text = buffer.str();
  }
  const std::size_t end = text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1;
  if (end == 0 && !std::string(kHeader).starts_with(text)) {
    throw InputError(spelled("--csv") + ": " + path_.string() +
                     ": not a campaign's rows (no header line); name another file");
  }
  existing_ = read_campaign_csv(path_);
  const std::size_t designs = c.vehicles.size() * c.soils.size();
  std::vector<bool> seen(task_count(c), false);
  std::size_t line = 1;
  for (const CampaignRow& r : existing_) {
    ++line;
    if (r.task >= task_count(c) || r.site_seed != site_seed(c, r.task / designs)) {
      throw InputError(spelled("--csv") + ": " + path_.string() + ":" + std::to_string(line) +
                       ": task " + std::to_string(r.task) + " (site seed " +
                       std::to_string(r.site_seed) + ") is not a task of campaign " + c.id +
                       " as " + c.origin + " now defines it; name another file");
    }
    if (seen[r.task]) {
      throw InputError(spelled("--csv") + ": " + path_.string() + ":" + std::to_string(line) +
                       ": task " + std::to_string(r.task) + " is there twice");
    }
    seen[r.task] = true;
  }
  if (end == 0) {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out << campaign_csv_header();
    if (!out) throw InputError(spelled("--csv") + ": " + path_.string() + ": cannot be written");
  } else {
    std::filesystem::resize_file(path_, end, ec);
    if (ec) {
      throw InputError(spelled("--csv") + ": " + path_.string() + ": cannot be cut to its " +
                       "complete rows: " + ec.message());
    }
  }
}

void CampaignCsv::append(const CampaignRow& row) {
  std::ofstream out(path_, std::ios::binary | std::ios::app);
  out << campaign_csv_line(row);
  out.flush();
  if (!out) throw InputError(spelled("--csv") + ": " + path_.string() + ": cannot be written");
}

std::string campaign_csv_header() {
  return std::string(kHeader) + "\n";
}

std::string campaign_csv_line(const CampaignRow& r) {
  std::string s = std::to_string(r.task);
  for (const std::string& cell :
       {std::to_string(r.site_seed), csv_cell(r.vehicle), csv_cell(r.soil), csv_cell(r.status),
        csv_cell(r.reason), number_text(r.energy), number_text(r.time), number_text(r.distance),
        number_text(r.max_torque), number_text(r.max_slip), number_text(r.max_sinkage),
        number_text(r.planned_energy), csv_cell(r.detail)}) {
    s += ',';
    s += cell;
  }
  s += '\n';
  return s;
}

std::vector<CampaignRow> read_campaign_csv(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot be read");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  std::vector<CampaignRow> rows;
  std::size_t at = 0, line_no = 0;
  while (at < text.size()) {
    const std::size_t nl = text.find('\n', at);
    if (nl == std::string::npos) break;  // cut short by an interruption: dropped
    const std::string line = text.substr(at, nl - at);
    at = nl + 1;
    ++line_no;
    const std::string where = path.string() + ":" + std::to_string(line_no) + ": ";
    if (line_no == 1) {
      if (line != kHeader) {
        throw InputError(where + "not a campaign's rows: the header must be \"" +
                         std::string(kHeader) + "\"");
      }
      continue;
    }
    const std::vector<std::string> cells = csv_cells(line);
    if (cells.size() != 14) {
      throw InputError(where + "a row has 14 cells, this one " + std::to_string(cells.size()));
    }
    CampaignRow r;
    const auto whole = [&](const std::string& cell, const char* key) {
      std::uint64_t v = 0;
      const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), v);
      if (ec != std::errc() || end != cell.data() + cell.size()) {
        throw InputError(where + key + ": must be a whole number, got \"" + cell + "\"");
      }
      return v;
    };
    const auto real = [&](const std::string& cell, const char* key) {
      double v = 0.0;
      const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), v);
      if (ec != std::errc() || end != cell.data() + cell.size() || !std::isfinite(v)) {
        throw InputError(where + key + ": must be a finite number, got \"" + cell + "\"");
      }
      return v;
    };
    r.task = static_cast<std::size_t>(whole(cells[0], "task"));
    r.site_seed = whole(cells[1], "site_seed");
    r.vehicle = cells[2];
    r.soil = cells[3];
    r.status = cells[4];
    r.reason = cells[5];
    r.energy = real(cells[6], "energy_J");
    r.time = real(cells[7], "time_s");
    r.distance = real(cells[8], "distance_m");
    r.max_torque = real(cells[9], "max_torque_N_m");
    r.max_slip = real(cells[10], "max_slip");
    r.max_sinkage = real(cells[11], "max_sinkage_m");
    r.planned_energy = real(cells[12], "planned_energy_J");
    r.detail = cells[13];
    rows.push_back(std::move(r));
  }
  return rows;
}

std::optional<Quantiles> quantiles(std::vector<double> x) {
  std::erase_if(x, [](double v) { return !std::isfinite(v); });
  if (x.empty()) return std::nullopt;
  std::sort(x.begin(), x.end());
  const auto at = [&](double p) {
    const double h = p * static_cast<double>(x.size() - 1);
    const auto lo = static_cast<std::size_t>(std::floor(h));
    const std::size_t hi = std::min(lo + 1, x.size() - 1);
    return x[lo] + (h - static_cast<double>(lo)) * (x[hi] - x[lo]);
  };
  return Quantiles{at(0.05), at(0.5), at(0.95)};
}

std::array<double, 2> wilson_interval(std::size_t successes, std::size_t trials) {
  if (trials == 0) return {0.0, 1.0};
  constexpr double z = 1.959963984540054;  // the standard normal's 97.5th percentile
  const double n = static_cast<double>(trials);
  const double p = static_cast<double>(successes) / n;
  const double z2 = z * z;
  const double centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
  const double half = z / (1.0 + z2 / n) * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  // At no success or no failure the limit is 0 or 1 exactly (the root of the score equation
  // at p); the formula reaches it only to rounding.
  return {successes == 0 ? 0.0 : std::clamp(centre - half, 0.0, p),
          successes == trials ? 1.0 : std::clamp(centre + half, p, 1.0)};
}

std::vector<DesignSummary> summarize(const Campaign& c, const std::vector<CampaignRow>& rows) {
  const std::size_t designs = c.vehicles.size() * c.soils.size();
  std::vector<DesignSummary> out(designs);
  std::vector<std::vector<double>> energy(designs), time(designs), torque(designs), slip(designs),
      sinkage(designs);
  // The worst task: the failure that got least far, else the success of most energy (the
  // first such in task order).
  std::vector<const CampaignRow*> worst(designs, nullptr);
  const auto worse = [](const CampaignRow& a, const CampaignRow& b) {
    if (a.success() != b.success()) return !a.success();
    return a.success() ? a.energy > b.energy : a.distance < b.distance;
  };
  for (const CampaignRow& r : rows) {
    const std::size_t d = r.task % designs;
    DesignSummary& s = out[d];
    if (s.tasks == 0) {
      s.vehicle = r.vehicle;
      s.soil = r.soil;
    }
    ++s.tasks;
    if (r.success()) {
      ++s.successes;
      energy[d].push_back(r.energy);
      time[d].push_back(r.time);
      torque[d].push_back(r.max_torque);
      slip[d].push_back(r.max_slip);
      sinkage[d].push_back(r.max_sinkage);
    } else {
      ++s.failures[r.reason];
    }
    if (worst[d] == nullptr || worse(r, *worst[d]) ||
        (!worse(*worst[d], r) && r.task < worst[d]->task)) {
      worst[d] = &r;
    }
  }
  for (std::size_t d = 0; d < designs; ++d)
    if (worst[d] != nullptr) out[d].worst = worst[d]->task;
  for (std::size_t d = 0; d < designs; ++d) {
    DesignSummary& s = out[d];
    if (s.tasks == 0) {
      s.vehicle = c.vehicles[d / c.soils.size()];
      s.soil = c.soils[d % c.soils.size()];
    }
    s.interval = wilson_interval(s.successes, s.tasks);
    s.energy = quantiles(energy[d]);
    s.time = quantiles(time[d]);
    s.max_torque = quantiles(torque[d]);
    s.max_slip = quantiles(slip[d]);
    s.max_sinkage = quantiles(sinkage[d]);
  }
  return out;
}

namespace {

json::Value quantile_json(const std::optional<Quantiles>& q) {
  if (!q) return nullptr;
  json::Value v;
  v["p5"] = q->p5;
  v["p50"] = q->p50;
  v["p95"] = q->p95;
  return v;
}

std::string failures_text(const DesignSummary& s) {
  std::string t;
  for (const auto& [reason, count] : s.failures) {
    if (!t.empty()) t += ", ";
    t += reason + " " + std::to_string(count);
  }
  return t.empty() ? "none" : t;
}

std::string quantile_text(const std::optional<Quantiles>& q, double scale = 1.0) {
  if (!q) return "-";
  return format_number(q->p5 * scale) + " / " + format_number(q->p50 * scale) + " / " +
         format_number(q->p95 * scale);
}

std::string rate_text(const DesignSummary& s) {
  return s.tasks == 0
             ? "-"
             : format_number(static_cast<double>(s.successes) / static_cast<double>(s.tasks)) +
                   " (" + std::to_string(s.successes) + "/" + std::to_string(s.tasks) + ")";
}

std::string interval_text(const DesignSummary& s) {
  return "[" + format_number(s.interval[0], 3) + ", " + format_number(s.interval[1], 3) + "]";
}

std::string what_line(const Campaign& c, std::size_t tasks) {
  return "terramech campaign: " + c.id + ", " + std::to_string(tasks) + " of " +
         std::to_string(task_count(c)) + " tasks (" + std::to_string(c.sites) + " sites x " +
         std::to_string(c.vehicles.size()) + " vehicles x " + std::to_string(c.soils.size()) +
         " soils), seed " + std::to_string(c.seed);
}

// "5 m,5 m" as "(5 m, 5 m)".
std::string campaign_point_text(const std::string& p) {
  const std::size_t comma = p.find(',');
  return comma == std::string::npos ? p
                                    : "(" + p.substr(0, comma) + ", " + p.substr(comma + 1) + ")";
}

std::string task_line(const Campaign& c) {
  const CampaignTask& t = c.task;
  std::string s = "task: ";
  if (t.route) {
    s += "route (least " + t.cost + ") from " + campaign_point_text(t.from) + " to " +
         campaign_point_text(t.to);
    for (const std::string& v : t.via)
      s += " via " + campaign_point_text(v);
    s += " (a point in a no-go cell moved up to " + t.snap + ")";
    s += t.drive ? ", then a drive along it" : ", not driven";
  } else {
    s += "drive from " + campaign_point_text(t.from) + " for " + t.distance +
         (t.heading.empty() ? "" : " heading " + t.heading);
  }
  return s;
}

std::string campaign_text(const Campaign& c, const std::vector<CampaignRow>& rows,
                          const std::vector<DesignSummary>& designs) {
  std::string out = what_line(c, rows.size()) + "\n" + task_line(c) + "\n\n";
  TextTable t;
  t.header = {"vehicle",         "soil", "success", "95 % interval", "energy [kJ] p5/p50/p95",
              "torque p95 [N m]"};
  t.numeric = {false, false, true, true, true, true};
  for (const DesignSummary& s : designs) {
    t.rows.push_back({s.vehicle, s.soil, rate_text(s), interval_text(s),
                      quantile_text(s.energy, 1e-3),
                      s.max_torque ? format_number(s.max_torque->p95) : "-"});
  }
  out += render_text_table(t);
  out += "\nFailures by reason:\n";
  for (const DesignSummary& s : designs)
    out += "  " + s.vehicle + " on " + s.soil + ": " + failures_text(s) + "\n";
  out +=
      "\nStatistics over the tasks that reached their goal; the interval is Wilson's score "
      "interval at 95 %.\nThe worst task of each design: ";
  bool first = true;
  for (const DesignSummary& d : designs) {
    if (d.tasks == 0) continue;
    out += (first ? "" : ", ") + d.vehicle + " on " + d.soil + " task " + std::to_string(d.worst);
    first = false;
  }
  out += " (re-run one with --only K; -o task.html gives its drive or route page).\n";
  return out;
}

json::Value campaign_json(const Campaign& c, const std::vector<CampaignRow>& rows,
                          const std::vector<DesignSummary>& designs) {
  json::Value by = json::Value::array();
  for (const DesignSummary& s : designs) {
    json::Value failures = json::Value::object();
    for (const auto& [reason, count] : s.failures)
      failures[reason] = count;
    json::Value d;
    d["vehicle"] = s.vehicle;
    d["soil"] = s.soil;
    d["tasks"] = s.tasks;
    d["successes"] = s.successes;
    d["success_rate"] =
        s.tasks == 0 ? json::Value(nullptr)
                     : json::Value(static_cast<double>(s.successes) / static_cast<double>(s.tasks));
    d["success_interval"] = json::Value::array({s.interval[0], s.interval[1]});
    d["energy"] = quantile_json(s.energy);
    d["time"] = quantile_json(s.time);
    d["max_torque"] = quantile_json(s.max_torque);
    d["max_slip"] = quantile_json(s.max_slip);
    d["max_sinkage"] = quantile_json(s.max_sinkage);
    d["failures"] = std::move(failures);
    d["worst_task"] = s.tasks == 0 ? json::Value(nullptr) : json::Value(s.worst);
    by.push_back(std::move(d));
  }
  json::Value v;
  v["campaign"] = c.id;
  v["file"] = c.origin;
  v["seed"] = std::to_string(c.seed);
  v["sites"] = c.sites;
  v["task"] = task_line(c).substr(6);
  v["tasks"] = rows.size();
  v["by_design"] = std::move(by);
  return v;
}

std::string campaign_page(const Campaign& c, const std::vector<CampaignRow>& rows,
                          const std::vector<DesignSummary>& designs) {
  std::string p = io::html_page_start("terramech campaign " + c.id);
  p += "<h1>Campaign " + io::escape_html(c.id) + "</h1>\n<p>" +
       io::escape_html(what_line(c, rows.size())) + "<br>" + io::escape_html(task_line(c)) +
       "</p>\n<table>\n<tr><th>design</th><th>vehicle</th><th>soil</th><th>success</th><th>95 % "
       "interval</th><th>energy p5 / p50 / p95 [kJ]</th><th>peak torque p95 [N m]</th>"
       "<th>failures</th><th>worst task</th></tr>\n";
  for (std::size_t k = 0; k < designs.size(); ++k) {
    const DesignSummary& s = designs[k];
    p += "<tr><td>" + std::to_string(k + 1) + "</td><td>" + io::escape_html(s.vehicle) +
         "</td><td>" + io::escape_html(s.soil) + "</td><td>" + rate_text(s) + "</td><td>" +
         interval_text(s) + "</td><td>" + quantile_text(s.energy, 1e-3) + "</td><td>" +
         (s.max_torque ? format_number(s.max_torque->p95) : "-") + "</td><td>" +
         io::escape_html(failures_text(s)) + "</td><td>" +
         (s.tasks == 0 ? std::string("-")
                       : "<span class=\"worst\" title=\"--only " + std::to_string(s.worst) +
                             " -o task.html\">" + std::to_string(s.worst) + "</span>") +
         "</td></tr>\n";
  }
  p += "</table>\n<p>Statistics over the tasks that reached their goal; the interval is Wilson's "
       "score interval at 95 %. Re-run a task alone with <code>--only K</code>; <code>terramech "
       "campaign " +
       io::escape_html(c.origin) +
       " --only K -o task.html</code> opens it as its own page: its drive page (the site in 3-D, "
       "the path and the per-wheel plots), or its route's when it plans a route only or finds "
       "none.</p>\n";
  // Success rates as horizontal bars with their intervals as whiskers, one row per design.
  const std::size_t n = designs.size();
  const int row_h = 30, left = 260, width = 420;
  const int h = static_cast<int>(n) * row_h + 40;
  p += "<h2>Success rate by design, with its 95 % interval</h2>\n<svg "
       "xmlns=\"http://www.w3.org/2000/svg\" width=\"" +
       std::to_string(left + width + 40) + "\" height=\"" + std::to_string(h) +
       "\" font-family=\"sans-serif\" font-size=\"13\">\n";
  for (int tick = 0; tick <= 10; tick += 2) {
    const double x = left + width * tick / 10.0;
    p += "<line x1=\"" + format_number(x) + "\" y1=\"0\" x2=\"" + format_number(x) + "\" y2=\"" +
         std::to_string(h - 25) + "\" stroke=\"#ddd\"/><text x=\"" + format_number(x) + "\" y=\"" +
         std::to_string(h - 8) + "\" text-anchor=\"middle\">" + format_number(tick / 10.0) +
         "</text>\n";
  }
  for (std::size_t k = 0; k < n; ++k) {
    const DesignSummary& s = designs[k];
    const int y = static_cast<int>(k) * row_h + 5;
    const double rate =
        s.tasks == 0 ? 0.0 : static_cast<double>(s.successes) / static_cast<double>(s.tasks);
    p += "<text x=\"" + std::to_string(left - 8) + "\" y=\"" + std::to_string(y + 17) +
         "\" text-anchor=\"end\">" + io::escape_html(s.vehicle + " on " + s.soil) + "</text>";
    p += "<rect x=\"" + std::to_string(left) + "\" y=\"" + std::to_string(y + 4) + "\" width=\"" +
         format_number(width * rate) + "\" height=\"16\" fill=\"#1f77b4\"/>";
    const double lo = left + width * s.interval[0], hi = left + width * s.interval[1];
    p += "<line x1=\"" + format_number(lo) + "\" y1=\"" + std::to_string(y + 12) + "\" x2=\"" +
         format_number(hi) + "\" y2=\"" + std::to_string(y + 12) +
         "\" stroke=\"#d62728\" stroke-width=\"2\"/>";
    for (const double x : {lo, hi}) {
      p += "<line x1=\"" + format_number(x) + "\" y1=\"" + std::to_string(y + 6) + "\" x2=\"" +
           format_number(x) + "\" y2=\"" + std::to_string(y + 18) +
           "\" stroke=\"#d62728\" stroke-width=\"2\"/>";
    }
    p += "\n";
  }
  p += "</svg>\n";
  // The energy of the arrived tasks, a histogram per design (ten bins over all designs' range).
  std::vector<double> all;
  for (const CampaignRow& r : rows)
    if (r.success()) all.push_back(r.energy * 1e-3);
  p += "<h2>Energy of the tasks that reached their goal</h2>\n";
  if (all.empty()) p += "<p>No task reached its goal.</p>\n";
  const double lo = all.empty() ? 0.0 : *std::min_element(all.begin(), all.end());
  const double hi = all.empty() ? 1.0 : *std::max_element(all.begin(), all.end());
  const double bin = hi > lo ? (hi - lo) / 10.0 : std::max(1e-3, 0.05 * std::abs(lo));
  for (std::size_t k = 0; k < n && !all.empty(); ++k) {
    std::vector<double> counts(10, 0.0);
    for (const CampaignRow& r : rows) {
      if (!r.success() || r.task % n != k) continue;
      const auto b =
          static_cast<std::size_t>(std::clamp(std::floor((r.energy * 1e-3 - lo) / bin), 0.0, 9.0));
      counts[b] += 1.0;
    }
    io::PlotSeries bars{.name = "tasks", .points = {}, .bar_width = 0.9 * bin};
    for (std::size_t b = 0; b < counts.size(); ++b)
      bars.points.push_back({lo + (static_cast<double>(b) + 0.5) * bin, counts[b], true});
    io::PlotSpec spec{.title = designs[k].vehicle + " on " + designs[k].soil,
                      .x_label = "energy [kJ]",
                      .y_label = "tasks [-]",
                      .series = {bars},
                      .y_span = {0.0},
                      .legend = false,  // the title names the one series
                      .empty_note = "no task of this design reached its goal"};
    p += io::svg_plot(spec);
  }
  return p + io::html_page_end();
}

}  // namespace

Fields fields(CampaignInputs& o) {
  return {{.name = "CAMPAIGN",
           .kind = FieldKind::path,
           .target = &o.file,
           .help = "The campaign file (YAML: id, sites, vehicles, soils, task; docs/campaigns.md)",
           .required = true},
          {.name = "vehicle_dir",
           .kind = FieldKind::path,
           .target = &o.vehicle_dir,
           .help = "Directory of vehicle files (default: TERRAMECH_VEHICLE_DIR, else the "
                   "project's vehicles/)"},
          {.name = "soil_dir",
           .kind = FieldKind::path,
           .target = &o.soil_dir,
           .help = "Directory of soil files (default: TERRAMECH_SOIL_DIR, else the project's "
                   "soils/)"},
          {.name = "threads",
           .kind = FieldKind::whole,
           .target = &o.threads,
           .help = "Tasks run at once, in this process",
           .shown_default = "the hardware's threads"},
          {.name = "only",
           .kind = FieldKind::whole,
           .target = &o.only,
           .help = "Run task K alone (0-based): the same row as in the whole campaign"},
          {.name = "csv",
           .kind = FieldKind::path,
           .target = &o.csv,
           .help = "Write one row per task here as the rows come, in task order"},
          {.name = "resume",
           .kind = FieldKind::flag,
           .target = &o.resume,
           .help = "Continue the --csv file of an interrupted campaign from its complete rows"}};
}

void check_campaign_on_dask(const CampaignInputs& o, bool scheduler, bool workers) {
  if (scheduler && workers) {
    throw InputError(spelled("scheduler") + " names a running cluster and " + spelled("workers") +
                     " starts one: give one of them");
  }
  if (!o.threads.empty()) {
    throw InputError(spelled("threads") + " is the in-process runner's: leave it out with " +
                     spelled(scheduler ? "scheduler" : "workers"));
  }
  if (o.csv.empty()) {
    throw InputError("a campaign on Dask writes its rows to a file: give " + spelled("csv"));
  }
  if (o.resume && !o.only.empty()) {
    throw InputError(spelled("only") + " runs one task into a rows file of its own; " +
                     spelled("resume") + " continues a whole campaign's: give one of them");
  }
}

CampaignRun campaign(CampaignInputs o,
                     const std::function<void(std::size_t, std::size_t)>& progress) {
  check(fields(o));
  if (o.resume && o.csv.empty()) {
    throw InputError(spelled("--resume") + " continues the rows file: give " + spelled("--csv"));
  }
  if (o.resume && !o.only.empty()) {
    throw InputError(spelled("--only") + " runs one task into a rows file of its own; " +
                     spelled("--resume") + " continues a whole campaign's: give one of them");
  }
  CampaignRun run;
  run.campaign = load_campaign(o.file, o.vehicle_dir, o.soil_dir);
  const Campaign& c = run.campaign;
  const unsigned threads =
      o.threads.empty() ? 0U
                        : static_cast<unsigned>(whole_number_option("threads", o.threads, 1, 256));
  std::optional<std::size_t> only;
  if (!o.only.empty()) {
    only = static_cast<std::size_t>(
        whole_number_option("only", o.only, 0, std::numeric_limits<std::uint32_t>::max()));
  }
  if (!o.csv.empty()) check_not_input("--csv", o.csv);
  if (o.task_page) {
    if (!only) {
      throw InputError(spelled("--only") + " names the task whose page the HTML is: give it");
    }
    if (!o.csv.empty()) {
      throw InputError(spelled("--only") + " in HTML writes the task's page, not its row: give " +
                       spelled("--csv") + " without HTML, or the page without " + spelled("--csv"));
    }
    run.page = campaign_task_page(c, *only);
    return run;
  }
  std::optional<CampaignCsv> csv;
  if (!o.csv.empty()) csv.emplace(c, o.csv, o.resume);
  if (csv) run.rows = csv->existing();
  const std::vector<std::size_t> tasks = campaign_tasks(c, only, run.rows);
  const std::size_t total = run.rows.size() + tasks.size();
  if (progress) progress(run.rows.size(), total);
  run_campaign(c, tasks, threads, [&](const CampaignRow& row) {
    if (csv) csv->append(row);
    run.rows.push_back(row);
    if (progress) progress(run.rows.size(), total);
  });
  std::stable_sort(run.rows.begin(), run.rows.end(),
                   [](const CampaignRow& a, const CampaignRow& b) { return a.task < b.task; });
  return run;
}

Document campaign_document(const Campaign& c, const std::vector<CampaignRow>& rows,
                           const std::string& format) {
  const std::vector<DesignSummary> designs = summarize(c, rows);
  if (format == "json") return {format, campaign_json(c, rows, designs), {}};
  if (format == "html") return {format, {}, campaign_page(c, rows, designs)};
  return {format, {}, campaign_text(c, rows, designs)};
}

}  // namespace terramech::app
