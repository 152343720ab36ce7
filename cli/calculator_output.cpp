#include "calculator_output.hpp"

#include "terramech/io/format.hpp"

namespace terramech::cli {

json::Value slip_json(const SlipSpec& spec, bool given) {
  if (!given) return nullptr;
  if (!spec.is_range) return spec.values.front();
  return json::Object{{"start", spec.start}, {"stop", spec.stop}, {"step", spec.step}};
}

std::string slip_text(const SlipSpec& spec, bool given) {
  if (!given) return "none (towed, zero thrust)";
  if (!spec.is_range) return format_number(spec.values.front());
  return format_number(spec.start) + " to " + format_number(spec.stop) + " in steps of " +
         format_number(spec.step);
}

const std::vector<std::string>& calculator_formats() {
  static const std::vector<std::string> formats{"text", "json", "csv", "html"};
  return formats;
}

std::string render(const CalculatorOutput& out, const std::string& format) {
  if (format == "json") return json::dump(calculator_json(out));
  if (format == "csv") return calculator_csv(out);
  if (format == "html") return calculator_html(out);
  return calculator_text(out);
}

}  // namespace terramech::cli
