#include "soil_command.hpp"

#include <filesystem>
#include <initializer_list>
#include <iostream>
#include <sstream>

#include "common.hpp"
#include "output_options.hpp"
#include "terramech/error.hpp"
#include "terramech/io/csv_context.hpp"
#include "terramech/io/format.hpp"
#include "terramech/io/input_file.hpp"
#include "terramech/io/json.hpp"
#include "terramech/io/message.hpp"
#include "terramech/soil/soil_database.hpp"
#include "terramech/soil/soil_file.hpp"
#include "terramech/soil/soil_json.hpp"
#include "terramech/soil/soil_text.hpp"

namespace terramech::cli {
namespace {

std::string rows_text(const std::vector<std::pair<std::string, std::string>>& rows) {
  std::size_t width = 0;
  for (const auto& r : rows)
    width = std::max(width, r.first.size());
  std::string out;
  for (const auto& [k, v] : rows)
    out += k + std::string(width - k.size() + 2, ' ') + v + "\n";
  return out;
}

std::string list(const SoilDatabase& db, const std::string& format) {
  std::vector<Soil> soils;
  for (const auto& [id, text] : db.snapshot())
    soils.push_back(parse_soil(text, db.file_of(id).string(), id));
  std::ostringstream out;
  if (format == "json") {
    json::Array all;
    for (const auto& s : soils)
      all.push_back(soil_json(s));
    return json::dump(std::move(all));
  }
  if (format == "csv") {
    return csv_context({"terramech soil list: " + std::to_string(soils.size()) + " soils in " +
                        db.directory().string()}) +
           soil_list_csv(soils);
  }
  out << soil_list_table(soils);
  out << soils.size() << " soils in " << db.directory().string() << "\n";
  return out.str();
}

int diff(const SoilDatabase& db, const std::string& a, const std::string& b) {
  const auto ra = soil_rows(db.load(a));
  const auto rb = soil_rows(db.load(b));
  int differences = 0;
  auto value_in = [](const auto& rows, const std::string& key) -> std::string {
    for (const auto& [k, v] : rows) {
      if (k == key) return v;
    }
    return "(none)";
  };
  std::vector<std::string> keys;
  for (const auto& r : ra)
    keys.push_back(r.first);
  for (const auto& r : rb) {
    if (std::find(keys.begin(), keys.end(), r.first) == keys.end()) keys.push_back(r.first);
  }
  for (const auto& k : keys) {
    const std::string va = value_in(ra, k);
    const std::string vb = value_in(rb, k);
    if (va == vb) continue;
    ++differences;
    std::cout << k << ":\n  " << a << ": " << va << "\n  " << b << ": " << vb << "\n";
  }
  if (differences == 0) std::cout << a << " and " << b << " have the same parameters\n";
  return 0;
}

// Reads never complete an interrupted edit (a directory from elsewhere is not trusted to
// write): they say that one is pending.
void warn_if_recovery_pending(const SoilDatabase& db) {
  if (!db.recovery_pending()) return;
  std::cerr << "terramech: warning: soil directory " << one_line(db.directory().string())
            << " holds the journal of an interrupted edit; it is read as the interruption left "
               "it until `terramech soil recover` or the next edit completes it\n";
}

// `-o` of a read (show, list, export) never writes into the database: a file there would be a
// soil (or replace one) without the lock, the validation or a backup.
void refuse_output_in_database(const SoilDatabase& db, const std::string& output) {
  if (output.empty()) return;
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path real = fs::weakly_canonical(fs::absolute(output, ec), ec);
  const fs::path dir = fs::weakly_canonical(fs::absolute(db.directory(), ec), ec);
  if (ec) return;
  const fs::path parent = real.parent_path();
  if (parent == dir || parent == dir / ".backup") {
    throw InputError("-o: \"" + one_line(output) + "\" is in the soil database " +
                     one_line(db.directory().string()) +
                     ", which only soil add, set, rename, remove and import write; write the "
                     "output elsewhere");
  }
}

std::string need(const std::vector<std::string>& words, std::size_t count, const char* usage) {
  if (words.size() < count) throw InputError(std::string("usage: terramech soil ") + usage);
  return words.front();
}

}  // namespace

CLI::App* setup_soil(CLI::App& app, SoilCommandOptions& o) {
  auto* soil = app.add_subcommand(kSoilCommand.name, kSoilCommand.description);
  soil->require_subcommand(1);
  soil->add_option("--soil-dir", o.soil_dir,
                   "Soil directory (default: $TERRAMECH_SOIL_DIR, then the project's soils/)");
  const std::string wait_help =
      "Seconds an edit waits for another edit's lock (default: " + format_number(kDefaultLockWait) +
      ")";
  soil->add_option("--wait", o.wait, wait_help)->type_name("SECONDS");
  // The subcommand's words as positionals named for what they take (`soil rename OLD NEW`), all
  // into o.words in order (CLI11 runs the callbacks in the order of declaration); with `repeat`
  // the last takes any number from 1. `show A B` is refused rather than B ignored.
  struct Word {
    const char* name;
    const char* what;
  };
  auto words = [&o, &wait_help](CLI::App* sub, std::initializer_list<Word> names, bool repeat) {
    std::size_t k = 0;
    for (const Word& word : names) {
      CLI::Option* option = nullptr;
      if (repeat && ++k == names.size()) {
        option = sub->add_option_function<std::vector<std::string>>(
            word.name,
            [&o](const std::vector<std::string>& v) {
              o.words.insert(o.words.end(), v.begin(), v.end());
            },
            word.what);
      } else {
        option = sub->add_option_function<std::string>(
            word.name, [&o](const std::string& v) { o.words.push_back(v); }, word.what);
      }
      option->type_name("")->required();
    }
    sub->add_option("--soil-dir", o.soil_dir, "Soil directory");
    sub->add_option("--wait", o.wait, wait_help)->type_name("SECONDS");
  };
  auto* list_cmd = soil->add_subcommand("list", "List the soils");
  add_output_options(*list_cmd, o.format, o.output, {"text", "json", "csv"});
  list_cmd->add_option("--soil-dir", o.soil_dir, "Soil directory");
  auto* show = soil->add_subcommand("show", "Show one soil");
  words(show, {{"ID", "The soil's id"}}, false);
  add_output_options(*show, o.format, o.output, {"text", "json", "yaml"});
  words(soil->add_subcommand("add", "Add a soil from a file (a path) or from KEY=VALUE pairs"),
        {{"FILE|KEY=VALUE", "A path to a soil file, or KEY=VALUE pairs"}}, true);
  words(soil->add_subcommand("set", "Change values: set ID KEY=VALUE..."),
        {{"ID", "The soil's id"}, {"KEY=VALUE", "The values to set, one or more"}}, true);
  words(soil->add_subcommand("rename", "Rename a soil: rename OLD NEW"),
        {{"OLD", "The soil's id"}, {"NEW", "Its new id"}}, false);
  words(soil->add_subcommand("remove", "Remove a soil (its last version stays in .backup/)"),
        {{"ID", "The soil's id"}}, false);
  auto* recover = soil->add_subcommand(
      "recover", "Complete an edit that a crash interrupted and remove its temporary files");
  recover->add_option("--soil-dir", o.soil_dir, "Soil directory");
  recover->add_option("--wait", o.wait, wait_help)->type_name("SECONDS");
  auto* validate = soil->add_subcommand("validate", "Validate every soil file of a directory");
  validate->add_option("DIR", o.directory, "Directory path (default: the soil directory)")
      ->type_name("");
  validate->add_option("--soil-dir", o.soil_dir, "Soil directory");
  auto* import =
      soil->add_subcommand("import", "Import soils from a CSV file (a path) written by export");
  words(import, {{"FILE.csv", "A CSV file written by soil export (a path)"}}, false);
  import->add_flag("--replace", o.replace, "Replace soils that exist");
  auto* exp = soil->add_subcommand("export", "Export every soil");
  add_output_options(*exp, o.format, o.output, {"csv", "json", "yaml"});
  exp->add_option("--soil-dir", o.soil_dir, "Soil directory");
  words(soil->add_subcommand("diff", "Compare two soils: diff A B"),
        {{"A", "The first soil's id"}, {"B", "The second soil's id"}}, false);
  return soil;
}

int run_soil(const CLI::App& soil_app, const SoilCommandOptions& o) {
  const CLI::App* sub = soil_app.get_subcommands().front();
  const std::string name = sub->get_name();
  if (name == "validate") {
    const std::filesystem::path dir =
        o.directory.empty() ? soil_directory(o.soil_dir) : std::filesystem::path(o.directory);
    const SoilDatabase db(dir);
    warn_if_recovery_pending(db);
    const auto snapshot = db.snapshot();
    std::vector<std::string> problems;
    for (const auto& [id, text] : snapshot) {
      try {
        (void)parse_soil(text, db.file_of(id).string(), id);
      } catch (const InputError& e) {
        problems.emplace_back(e.what());
      }
    }
    for (const auto& p : problems)
      std::cout << p << "\n";
    const auto count = snapshot.size();
    if (!problems.empty()) {
      std::cout << problems.size() << " of " << count << " soils in " << dir.string()
                << " are invalid\n";
      return 1;
    }
    std::cout << count << " soils in " << dir.string() << " are valid\n";
    return 0;
  }
  const double wait =
      o.wait.empty()
          ? kDefaultLockWait
          : option_in_range("--wait", o.wait, QuantityKind::dimensionless, 0.0, 3600.0, true);
  SoilDatabase db(soil_directory(o.soil_dir), wait);
  const auto& w = o.words;
  if (name == "list" || name == "show" || name == "export" || name == "diff") {
    refuse_output_in_database(db, o.output);
    warn_if_recovery_pending(db);
  }
  if (name == "list") {
    emit({o.format, o.output},
         list(db, output_format({o.format, o.output}, {"text", "json", "csv"})));
    return 0;
  }
  if (name == "show") {
    const std::string format = output_format({o.format, o.output}, {"text", "json", "yaml"});
    const std::string id = w.front();
    if (format == "yaml") {
      emit({format, o.output}, db.text(id));
    } else if (format == "json") {
      emit({format, o.output}, json::dump(soil_json(db.load(id))));
    } else {
      emit({format, o.output},
           id + " (" + db.file_of(id).string() + ")\n" + rows_text(soil_rows(db.load(id))));
    }
    return 0;
  }
  if (name == "add") {
    need(w, 1, "add FILE | add KEY=VALUE...");
    std::string id;
    if (w.size() == 1 && w.front().find('=') == std::string::npos) {
      id = db.add(read_input_file(w.front()), w.front());
    } else {
      Assignments pairs = parse_assignments(w);
      id = db.add(yaml_from_assignments(pairs), "soil add");
    }
    std::cout << "added " << id << " (" << db.file_of(id).string() << ")\n";
    return 0;
  }
  if (name == "set") {
    need(w, 2, "set ID KEY=VALUE...");
    const std::vector<std::string> rest(w.begin() + 1, w.end());
    db.set(w.front(), parse_assignments(rest));
    std::cout << "changed " << w.front() << "; the previous version is in "
              << (db.directory() / ".backup").string() << "\n";
    return 0;
  }
  if (name == "rename") {
    need(w, 2, "rename OLD NEW");
    db.rename(w[0], w[1]);
    std::cout << "renamed " << w[0] << " to " << w[1] << "\n";
    return 0;
  }
  if (name == "remove") {
    const std::string id = need(w, 1, "remove ID");
    db.remove(id);
    std::cout << "removed " << id << "; its last version is in "
              << (db.directory() / ".backup").string() << "\n";
    return 0;
  }
  if (name == "recover") {
    const bool completed = db.recover();
    std::cout << "soil directory " << db.directory().string()
              << (completed ? ": completed an interrupted edit\n" : ": no interrupted edit\n");
    return 0;
  }
  if (name == "import") {
    const std::string file = need(w, 1, "import FILE.csv [--replace]");
    const auto ids = db.import_csv(read_input_file(file), file, o.replace);
    std::cout << "imported " << ids.size() << " soils\n";
    return 0;
  }
  if (name == "export") {
    const std::string format = output_format({o.format, o.output}, {"csv", "json", "yaml"});
    if (format == "csv") {
      emit({format, o.output}, db.export_csv());
    } else if (format == "yaml") {
      emit({format, o.output}, db.export_yaml());
    } else {
      json::Array all;
      for (const auto& [id, text] : db.snapshot())
        all.push_back(soil_json(parse_soil(text, db.file_of(id).string(), id)));
      emit({format, o.output}, json::dump(std::move(all)));
    }
    return 0;
  }
  if (name == "diff") {
    need(w, 2, "diff A B");
    return diff(db, w[0], w[1]);
  }
  throw InputError("unknown soil command \"" + name + "\"");
}

}  // namespace terramech::cli
