#include "terramech/synthesis/sweep.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <sstream>
#include <thread>

#include "io/yaml_fields.hpp"
#include "terramech/error.hpp"
#include "terramech/io/format.hpp"
#include "terramech/units/quantity.hpp"

namespace terramech {
namespace {

// A requirement or the objective: its metric and which extreme is its worst.
struct Slot {
  const Metric* metric = nullptr;
  bool worst_is_max = true;
};

double axis_value(const SweepAxis& a, long k) {
  return a.count == 1
             ? a.from
             : a.from + (a.to - a.from) * static_cast<double>(k) / static_cast<double>(a.count - 1);
}

// The design of grid index `index`, in mixed radix with the last axis fastest.
void grid_point(const std::vector<SweepAxis>& axes, std::size_t index, std::vector<double>& out) {
  for (std::size_t k = axes.size(); k-- > 0;) {
    const auto n = static_cast<std::size_t>(axes[k].count);
    out[k] = axis_value(axes[k], static_cast<long>(index % n));
    index /= n;
  }
}

struct Best {
  bool found = false;
  double objective = 0.0;
  std::size_t index = 0;
  std::vector<double> constraint_values;
};

constexpr std::size_t kSweepBlock = 1024;
constexpr std::size_t kMaxDesigns = 1'000'000'000;
constexpr std::size_t kMaxRows = 10'000'000;

}  // namespace

SweepAxis parse_sweep_axis(const std::string& spec) {
  const auto eq = spec.find('=');
  if (eq == std::string::npos) {
    throw InputError("SweepAxis spec: expected FIELD=FROM:TO:STEP or FIELD=FROM:TO/COUNT, got \"" +
                     spec + "\"");
  }
  SweepAxis a;
  a.field = spec.substr(0, eq);
  const auto& fields = design_fields();
  if (std::find(fields.begin(), fields.end(), a.field) == fields.end()) {
    const std::string close = detail::nearest(a.field, fields);
    throw InputError("SweepAxis spec: \"" + a.field + "\" is not a design field" +
                     (close.empty() ? "" : "; did you mean \"" + close + "\"?"));
  }
  // The project's one range convention (README, "Formats"): FROM:TO:STEP, as every range
  // option; a count where one is wanted is FROM:TO/COUNT.
  const std::string range = spec.substr(eq + 1);
  const std::string usage = "expected FROM:TO:STEP or FROM:TO/COUNT";
  const auto c1 = range.find(':');
  if (c1 == std::string::npos) {
    throw InputError("SweepAxis spec " + a.field + ": " + usage + ", got \"" + range + "\"");
  }
  const auto slash = range.find('/', c1 + 1);
  const auto c2 = slash != std::string::npos ? slash : range.find(':', c1 + 1);
  const bool stray = range.find_first_of(":/", c2 + 1) != std::string::npos ||
                     (slash != std::string::npos && range.find(':', c1 + 1) < slash);
  if (c2 == std::string::npos || stray) {
    throw InputError("SweepAxis spec " + a.field + ": " + usage + ", got \"" + range + "\"");
  }
  const QuantityKind kind =
      a.field == "wheels.count" ? QuantityKind::dimensionless : QuantityKind::length;
  auto value = [&](const std::string& text, const char* which) {
    try {
      return parse_quantity(text, kind, BareNumber::si);
    } catch (const InputError& e) {
      throw InputError("SweepAxis spec " + a.field + ": " + which + ": " + e.what());
    }
  };
  a.from = value(range.substr(0, c1), "FROM");
  a.to = value(range.substr(c1 + 1, c2 - c1 - 1), "TO");
  const std::string last = range.substr(c2 + 1);
  long n = 0;
  if (slash != std::string::npos) {
    char* end = nullptr;
    n = std::strtol(last.c_str(), &end, 10);
    if (last.empty() || *end != '\0' || n < 1 || n > 100'000'000) {
      throw InputError("SweepAxis spec " + a.field +
                       ": COUNT must be a whole number from 1 to 1e8, got \"" + last + "\"");
    }
  } else {
    const double step = value(last, "STEP");
    const double span = a.to - a.from;
    if (!(step > 0.0)) {
      throw InputError("SweepAxis spec " + a.field + ": STEP must be positive, got \"" + last +
                       "\"");
    }
    if (span > 0.0 && step > span) {
      // Before the one convention the third part was a count: say so rather than sweep one
      // value.
      throw InputError("SweepAxis spec " + a.field + ": STEP " + last +
                       " is larger than TO - FROM; a count of values is written FROM:TO/COUNT "
                       "(e.g. " +
                       a.field + "=" + range.substr(0, c2) + "/" + last + ")");
    }
    const double steps = span > 0.0 ? std::floor(span / step + 1e-9) : 0.0;
    if (steps + 1.0 > 1e8) {
      throw InputError("SweepAxis spec " + a.field + ": at most 1e8 values, got " +
                       format_number(steps + 1.0) + " from \"" + range + "\"");
    }
    n = static_cast<long>(steps) + 1;
    if (span > 0.0) a.to = a.from + steps * step;  // the last value the steps reach
  }
  a.count = n;
  if (a.field == "wheels.count") {
    // Every value of the grid must be a whole number of wheels.
    const bool whole = a.from >= 1.0 && a.from == std::floor(a.from) && a.to == std::floor(a.to);
    const double span = a.to - a.from;
    if (!whole || !(a.to >= a.from) ||
        (n > 1 && std::fmod(span, static_cast<double>(n - 1)) != 0.0) || (n == 1 && span != 0.0)) {
      throw InputError(
          "SweepAxis spec wheels.count: FROM, TO and STEP must be whole numbers >= 1 (e.g. "
          "wheels.count=4:8:2, or with a count 4:8/3), got " +
          range);
    }
  }
  const bool nonnegative = a.field == "wheels.grousers.height";
  if (!(a.from > 0.0 || (nonnegative && a.from >= 0.0)) || !(a.to >= a.from)) {
    throw InputError("SweepAxis spec " + a.field + ": need " + (nonnegative ? "0 <= " : "0 < ") +
                     "FROM <= TO, got " + range.substr(0, c2));
  }
  // Physical bounds, the same as a vehicle file's: at most 1000 wheels; lengths from 0.1 mm
  // (a grouser height may be 0) to 100 m.
  const bool wheels = a.field == "wheels.count";
  const StudyRange bounds = variable_range(a.field);  // a study's bounds
  const double low = bounds.min;
  const double high = bounds.max;
  if (a.from < low || a.to > high) {
    throw InputError("SweepAxis spec " + a.field + ": FROM and TO must be in [" +
                     format_number(low) + ", " + format_number(high) + "]" + (wheels ? "" : " m") +
                     ", got " + range.substr(0, c2));
  }
  return a;
}

SweepResult sweep_study(const Study& study, const std::vector<SweepAxis>& axes,
                        const SweepOptions& options) {
  if (axes.empty()) throw InputError("a sweep needs at least one axis");
  SweepResult result;
  result.axes = axes;
  std::size_t designs = 1;
  std::string product;
  for (const auto& a : axes)
    product += (product.empty() ? "" : " x ") + std::to_string(a.count);
  for (const auto& a : axes) {
    if (designs > kMaxDesigns / static_cast<std::size_t>(a.count)) {
      throw InputError("SweepAxis spec: the grid has " + product +
                       " designs, more than the 1e9 allowed");
    }
    designs *= static_cast<std::size_t>(a.count);
  }
  if (options.rows && designs > kMaxRows) {
    throw InputError(
        "SweepOptions::rows: at most 10,000,000 designs can be written, the grid has " +
        std::to_string(designs));
  }
  {
    Vehicle check = study.vehicle;  // an axis the vehicle lacks fails here, once
    for (const auto& a : axes)
      set_design_field(check, a.field, a.from);
  }
  std::vector<DesignField> fields;
  for (const auto& a : axes)
    fields.push_back(design_field_ref(a.field));
  const DesignPlan plan = plan_design(study);
  std::vector<Slot> slots;
  for (const auto& c : study.constraints)
    slots.push_back({&metric(c.metric), c.is_max});
  slots.push_back({&metric(study.objective.metric), study.objective.minimize});
  // The closed form (no operating point, no slope search, no rock field) is the fast case.
  result.closed_form =
      !plan.operating_point && !plan.max_slope && !plan.steering && !plan.mean_free_path;
  const std::size_t m = study.constraints.size();
  const int threads = options.threads > 0
                          ? options.threads
                          : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const std::size_t blocks = (designs + kSweepBlock - 1) / kSweepBlock;
  // Rows are written in grid order as soon as every earlier block is done, so that only the
  // blocks finished out of order are held in memory.
  std::vector<std::string> row_blocks(options.rows ? blocks : 0);
  std::vector<char> block_done(options.rows ? blocks : 0, 0);
  std::size_t next_to_write = 0;
  if (options.values) {
    if (designs > kMaxRows) {
      throw InputError("sweep: at most 10,000,000 designs can be kept, the grid has " +
                       std::to_string(designs));
    }
    options.values->assign(designs * slots.size(), 0.0);
  }
  std::atomic<std::size_t> next_block{0};
  std::atomic<std::size_t> done{0};
  std::atomic<bool> failed{false};
  std::mutex merge;
  std::exception_ptr error;
  std::vector<std::size_t> failing(m, 0);
  std::size_t feasible = 0;
  Best best;
  const bool minimize = study.objective.minimize;
  auto better = [&](double f, std::size_t index, const Best& b) {
    if (!b.found) return true;
    if (f != b.objective) return minimize ? f < b.objective : f > b.objective;
    return index < b.index;
  };

  auto worker = [&]() {
    try {
      Vehicle v = study.vehicle;
      std::vector<double> values(slots.size());
      DesignEvaluation e;
      std::vector<double> coords(axes.size());
      std::vector<std::size_t> my_failing(m, 0);
      std::size_t my_feasible = 0;
      Best my_best;
      std::ostringstream row;
      while (!failed.load(std::memory_order_relaxed)) {
        const std::size_t block = next_block.fetch_add(1);
        if (block >= blocks) break;
        const std::size_t first = block * kSweepBlock;
        const std::size_t last = std::min(designs, first + kSweepBlock);
        if (options.rows) row.str("");
        for (std::size_t index = first; index < last; ++index) {
          grid_point(axes, index, coords);
          // From the template each time (a wheel count also sets wheels per rut and driven
          // wheels from the current ones), copying only the parts a design field can change.
          v.wheels = study.vehicle.wheels;
          v.tracks = study.vehicle.tracks;
          v.legs = study.vehicle.legs;
          v.geometry = study.vehicle.geometry;
          for (std::size_t k = 0; k < axes.size(); ++k)
            set_design_field(v, fields[k], coords[k]);
          // One evaluation of the design on every soil and slope, read by every slot (in the
          // storage of the last one).
          e = evaluate_design(plan, v, std::move(e));
          for (std::size_t j = 0; j < slots.size(); ++j)
            values[j] = worst_value(plan, e, *slots[j].metric, slots[j].worst_is_max);
          bool ok = true;
          for (std::size_t j = 0; j < m; ++j) {
            const auto& c = study.constraints[j];
            const bool met = c.is_max ? values[j] <= c.limit : values[j] >= c.limit;
            if (!met) {
              ++my_failing[j];
              ok = false;
            }
          }
          if (ok) {
            ++my_feasible;
            if (better(values[m], index, my_best)) {
              my_best.found = true;
              my_best.objective = values[m];
              my_best.index = index;
              my_best.constraint_values.assign(values.begin(), values.end() - 1);
            }
          }
          if (options.values) {
            std::copy(values.begin(), values.end(),
                      options.values->begin() + static_cast<std::ptrdiff_t>(index * slots.size()));
          }
          if (options.rows) {
            std::string cells;
            for (const double x : coords) {
              append_round_trip_number(cells, x);
              cells.push_back(',');
            }
            // Angles in degrees, as the header says; a penalty is no figure (an empty cell).
            for (std::size_t j = 0; j < slots.size(); ++j) {
              if (!is_penalty(values[j])) {
                append_round_trip_number(cells, to_display(*slots[j].metric, values[j]));
              }
              cells.push_back(',');
            }
            row << cells;
            row << (ok ? "true" : "false") << '\n';
          }
        }
        if (options.rows) {
          std::lock_guard lock(merge);
          row_blocks[block] = row.str();
          block_done[block] = 1;
          while (next_to_write < blocks && block_done[next_to_write]) {
            *options.rows << row_blocks[next_to_write];
            std::string().swap(row_blocks[next_to_write]);
            ++next_to_write;
          }
        }
        done.fetch_add(last - first, std::memory_order_relaxed);
      }
      std::lock_guard lock(merge);
      feasible += my_feasible;
      for (std::size_t j = 0; j < m; ++j)
        failing[j] += my_failing[j];
      if (my_best.found && better(my_best.objective, my_best.index, best)) best = my_best;
    } catch (...) {
      std::lock_guard lock(merge);
      if (!error) error = std::current_exception();
      failed = true;
    }
  };

  if (options.rows) {
    // Units in the column names, as every CSV gives them.
    for (const auto& a : axes)
      *options.rows << a.field << (a.field.ends_with(".count") ? "" : "_m") << ',';
    for (const auto& slot : slots)
      *options.rows << csv_column(*slot.metric) << ',';
    *options.rows << "feasible\n";
  }
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::thread> pool;
  const int spawned =
      static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(threads), blocks));
  // Whatever happens on this thread (a thread that cannot start, a throwing progress
  // callback), the workers are stopped and joined before the exception leaves.
  auto join_all = [&] {
    for (auto& t : pool) {
      if (t.joinable()) t.join();
    }
  };
  try {
    for (int t = 0; t < spawned; ++t)
      pool.emplace_back(worker);
    while (options.progress && done.load() < designs && !failed.load()) {
      options.progress(done.load(), designs);
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  } catch (...) {
    failed = true;
    join_all();
    throw;
  }
  join_all();
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (error) std::rethrow_exception(error);
  if (options.progress) options.progress(designs, designs);

  result.designs = designs;
  result.evaluations = designs * study.soils.size() * study.slopes.size();
  result.feasible = feasible;
  result.failing = failing;
  result.threads = spawned;
  if (best.found) {
    result.has_best = true;
    result.best_objective = best.objective;
    result.best_constraint_values = best.constraint_values;
    std::vector<double> coords(axes.size());
    grid_point(axes, best.index, coords);
    for (std::size_t k = 0; k < axes.size(); ++k)
      result.best_design[axes[k].field] = coords[k];
  }

  return result;
}

}  // namespace terramech
