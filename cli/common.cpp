#include "common.hpp"

#include <iostream>
#include <map>

#include "output_file.hpp"
#include "terramech/app/face.hpp"

namespace terramech::cli {

CLI::Option* add_field(CLI::App& app, const app::Field& f) {
  const std::string name = app::spelled(f.name);
  const std::string help(f.help);
  CLI::Option* option = std::visit(
      [&](auto* target) -> CLI::Option* {
        using T = std::remove_pointer_t<decltype(target)>;
        if constexpr (std::is_same_v<T, bool>) {
          return app.add_flag(name, *target, help);
        } else {
          return app.add_option(name, *target, help);
        }
      },
      f.target);
  switch (f.kind) {
    case app::FieldKind::quantity:
      option->type_name(quantity_placeholder(f.quantity));
      break;
    case app::FieldKind::whole:
      option->type_name(kWholeNumberPlaceholder);
      break;
    default:
      break;
  }
  if (option->get_positional()) option->type_name("");
  if (!f.choices.empty()) {
    option->check(CLI::IsMember(std::vector<std::string>(f.choices.begin(), f.choices.end())));
  }
  if (!f.shown_default.empty()) option->default_str(std::string(f.shown_default));
  if (f.required) option->required();
  return option;
}

void add_fields(CLI::App& app, const app::Fields& fields) {
  for (const app::Field& f : fields)
    add_field(app, f);
  for (const app::Field& f : fields) {
    for (const std::string_view other : f.excludes) {
      if (app::find_field(fields, other) != nullptr) {
        field_option(app, f.name)->excludes(field_option(app, other));
      }
    }
  }
}

CLI::Option* field_option(CLI::App& app, std::string_view name) {
  return app.get_option(app::spelled(name));
}

void add_gravity_options(CLI::App& app, GravityOptions& options) {
  add_fields(app, app::fields(options));
}

void add_soil_options(CLI::App& app, SoilOptions& options) {
  add_fields(app, app::fields(options));
}

void add_grouser_options(CLI::App& app, GrouserOptions& options) {
  add_fields(app, app::fields(options));
}

void add_format_option(CLI::App& app, Format& format) {
  const std::map<std::string, Format> map{{"text", Format::text}, {"json", Format::json}};
  app.add_option("--format", format, "Output format: text or json")
      ->transform(CLI::CheckedTransformer(map, CLI::ignore_case))
      ->default_str("text")
      ->option_text("text|json (default: text)");
}

CLI::Option* add_bulldozing_option(CLI::App& app, std::string& bulldozing) {
  return add_field(app, app::bulldozing_field(bulldozing));
}

CLI::Option* add_model_option(CLI::App& app, std::string& model) {
  return with_model_check(add_field(app, app::model_field(model)));
}

CLI::Option* with_model_check(CLI::Option* option) {
  return option->check(
      [](const std::string& v) {
        try {
          app::check_model_word(v);
          return std::string();
        } catch (const InputError&) {
          return "must be bekker, wong-reece or test-data:FILE.csv, got \"" + v + "\"";
        }
      },
      "bekker|wong-reece|test-data:FILE");
}

void add_wheel_model_options(CLI::App& app, WheelModelOptions& o) {
  add_model_option(app, o.model);
  app::Fields rest = app::fields(o);
  rest.erase(rest.begin());  // the model, declared above with its check
  add_fields(app, rest);
}

void write_output(const std::string& path, const std::string& text) {
  if (path.empty()) {
    std::cout << text;
    return;
  }
  write_output_file("-o", path, text);
}

}  // namespace terramech::cli
