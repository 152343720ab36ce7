#include "sweep_output.hpp"

#include <iostream>

#include "common.hpp"
#include "output_file.hpp"
#include "progress_line.hpp"
#include "terramech/error.hpp"
#include "terramech/io/json.hpp"
#include "terramech/synthesis/sweep.hpp"
#include "terramech/synthesis/sweep_document.hpp"

namespace terramech::cli {

int run_sweep(const Study& study, const SynthOptions& o) {
  std::vector<SweepAxis> axes;
  for (const auto& spec : o.sweeps)
    axes.push_back(parse_sweep_axis(spec));
  SweepOptions options;
  options.threads = o.threads;
  ProgressLine bar("sweep", "designs");
  options.progress = [&bar](std::size_t done, std::size_t total) { bar.update(done, total); };
  // Written to a temporary file and renamed over the target, so a failed sweep leaves nothing.
  std::unique_ptr<AtomicFile> rows;
  if (!o.sweep_output.empty()) {
    rows = open_output_file("--sweep-output", o.sweep_output);
    options.rows = &rows->stream();
  }
  SweepResult r;
  try {
    r = sweep_study(study, axes, options);
    if (rows) rows->commit();
  } catch (...) {
    bar.erase();  // the error is the one line on standard error
    throw;
  }
  bar.erase();
  if (o.format == "json") {
    std::cout << json::dump(sweep_json(study, r));
  } else {
    std::cout << sweep_text(study, r);
  }
  return 0;
}

}  // namespace terramech::cli
