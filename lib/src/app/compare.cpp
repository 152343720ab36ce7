#include "terramech/app/compare.hpp"

#include "terramech/app/face.hpp"
#include "terramech/app/inputs.hpp"
#include "terramech/app/run_files.hpp"
#include "terramech/error.hpp"
#include "terramech/validation/compare.hpp"
#include "terramech/validation/compare_document.hpp"

namespace terramech::app {

Fields fields(CompareInputs& o) {
  return fields(o.soil) +
         Fields{{.name = "data",
                 .kind = FieldKind::path,
                 .target = &o.data,
                 .help = "Path to the test data CSV (units in the header; docs/json.md)",
                 .required = true},
                {.name = "model",
                 .target = &o.model,
                 .help = "bekker, wong-reece or all",
                 .choices = {"bekker", "wong-reece", "all"},
                 .shown_default = "all"},
                bulldozing_field(o.bulldozing)};
}

Document compare(CompareInputs o, const std::string& format) {
  check(fields(o));
  const Soil soil = find_soil(o.soil);
  note_input(o.data);
  const WheelTests tests = load_wheel_tests(o.data);
  std::vector<WheelModel> models;
  if (o.model == "all" || o.model == "bekker") models.push_back(WheelModel::bekker);
  if (o.model == "all" || o.model == "wong-reece") models.push_back(WheelModel::wong_reece);
  const BulldozingOnset bulldozing = parse_bulldozing(o.bulldozing);
  const auto comparison = compare_models(soil, tests, models, bulldozing);
  if (format == "json") return document_in(format, compare_json(soil, tests, comparison), {});
  return document_in(format, {},
                     format == "csv"    ? compare_csv(soil, tests, comparison)
                     : format == "html" ? compare_html(soil, tests, comparison, bulldozing)
                                        : compare_text(soil, tests, comparison));
}

}  // namespace terramech::app
