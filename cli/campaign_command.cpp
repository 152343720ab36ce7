#include "campaign_command.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <vector>

#include "terramech/app/face.hpp"
#include "terramech/app/inputs.hpp"
#include "terramech/app/run_files.hpp"
#include "terramech/error.hpp"
#include "terramech/io/message.hpp"

#include "common.hpp"
#include "output_options.hpp"
#include "progress_line.hpp"

#ifndef TERRAMECH_PYTHON_EXECUTABLE
#error "TERRAMECH_PYTHON_EXECUTABLE (the interpreter of campaign on Dask) must be defined"
#endif

extern "C" char** environ;

namespace terramech::cli {

namespace {

// The Python side of `--workers` and `--scheduler`: terramech.campaign (python/terramech/
// campaign.py) runs the tasks on Dask and appends the rows; its errors become one line and
// exit status 2. Arguments: file, csv, resume (1 or 0), only, scheduler, workers, vehicle_dir,
// soil_dir (empty: not given).
constexpr const char* kDaskRunner = R"py(import sys
if sys.path and sys.path[0] == "":
    del sys.path[0]  # the current directory (a source checkout's terramech/) is not the package
def fail(text):
    sys.stderr.write("terramech: campaign on Dask: " + " ".join(str(text).split()) + "\n")
    sys.exit(2)
try:
    import terramech
except ImportError as e:
    fail(sys.executable + " cannot import terramech's Python package (" + str(e) + "); build "
         "it (TERRAMECH_BUILD_PYTHON) or install it, or run without --workers and --scheduler")
try:
    import distributed
except ImportError as e:
    fail("dask.distributed is not installed (" + str(e) + "): apt-get install python3-distributed")
f, csv, resume, only, scheduler, workers, vdir, sdir = sys.argv[1:9]
try:
    terramech.campaign(f, csv=csv, resume=resume == "1", only=int(only) if only else None,
                       scheduler=scheduler or None, workers=int(workers) if workers else None,
                       vehicle_dir=vdir or None, soil_dir=sdir or None)
except KeyboardInterrupt:
    sys.exit(130)
except Exception as e:
    fail(type(e).__name__ + ": " + str(e))
)py";

// The directory of the running program.
std::filesystem::path program_dir() {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path() : self.parent_path();
}

// Runs `argv` (argv[0] looked up in PATH) with `extra_env` added to this process's environment
// and waits for it; returns its exit status (128 + the signal when a signal ended it).
int spawn_and_wait(const std::vector<std::string>& argv, const std::vector<std::string>& env) {
  std::vector<char*> args;
  for (const std::string& a : argv)
    args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  std::vector<char*> envp;
  for (const std::string& e : env)
    envp.push_back(const_cast<char*>(e.c_str()));
  envp.push_back(nullptr);
  pid_t pid = 0;
  const int error = posix_spawnp(&pid, args[0], nullptr, nullptr, args.data(), envp.data());
  if (error != 0) {
    throw InputError("campaign --workers and --scheduler run on Dask through Python, and " +
                     one_line(argv[0]) + " cannot be started: " + std::strerror(error) +
                     " (set TERRAMECH_PYTHON to the interpreter)");
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw InputError(std::string("campaign: waitpid: ") + std::strerror(errno));
  }
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return WEXITSTATUS(status);
}

// This process's environment with the build tree's Python package (beside the program's
// directory, as the build lays them out: build/cli/terramech and build/python/terramech/) put
// first on PYTHONPATH when it is there; an installed package is on the interpreter's own path.
std::vector<std::string> runner_environment() {
  std::vector<std::string> env;
  std::string python_path;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string entry = *e;
    if (entry.rfind("PYTHONPATH=", 0) == 0) {
      python_path = entry.substr(11);
    } else {
      env.push_back(entry);
    }
  }
  const std::filesystem::path tree = program_dir().parent_path() / "python";
  std::error_code ec;
  if (!program_dir().empty() && std::filesystem::exists(tree / "terramech" / "__init__.py", ec)) {
    python_path = tree.string() + (python_path.empty() ? "" : ":" + python_path);
  }
  if (!python_path.empty()) env.push_back("PYTHONPATH=" + python_path);
  return env;
}

// `campaign` on Dask (docs/campaigns.md, "On a cluster"): the checks of an in-process run, the
// tasks run by the Python package's runner into the rows file, then the summary of that file.
int run_on_dask(const CampaignOptions& o, const std::string& format) {
  const app::CampaignInputs& in = o.inputs;
  app::check_campaign_on_dask(in, !o.scheduler.empty(), !o.workers.empty());
  if (format == "html" && !in.only.empty()) {
    throw InputError(app::spelled("--only") +
                     " in HTML writes the task's page, in this process: leave "
                     "out --workers and --scheduler");
  }
  if (!o.workers.empty()) (void)app::whole_number_option("workers", o.workers, 1, 256);
  if (!in.only.empty()) (void)app::whole_number_option("only", in.only, 0, 4294967295ULL);
  app::check_not_input("--csv", in.csv);
  app::check_campaign_csv(in.csv, in.resume);  // before a cluster is started
  const app::Campaign c = app::load_campaign(in.file, in.vehicle_dir, in.soil_dir);
  const char* python = std::getenv("TERRAMECH_PYTHON");
  const std::string interpreter =
      python != nullptr && *python != '\0' ? python : TERRAMECH_PYTHON_EXECUTABLE;
  // Absolute paths: a worker on another machine reads the files at the same paths.
  const auto absolute = [](const std::string& path) {
    return path.empty() ? path : std::filesystem::absolute(path).string();
  };
  const int status = spawn_and_wait(
      {interpreter, "-c", kDaskRunner, absolute(in.file), absolute(in.csv), in.resume ? "1" : "0",
       in.only, o.scheduler, o.workers, absolute(in.vehicle_dir), absolute(in.soil_dir)},
      runner_environment());
  if (status != 0) return status;  // the runner has said why, on one line
  emit({format, o.output},
       app::rendered(app::campaign_document(c, app::read_campaign_csv(in.csv), format)));
  return 0;
}

}  // namespace

CLI::App* setup_campaign(CLI::App& app, CampaignOptions& o) {
  auto* cmd = app.add_subcommand(kCampaignCommand.name, kCampaignCommand.description);
  add_fields(*cmd, app::fields(o.inputs));
  cmd->add_option("--scheduler", o.scheduler,
                  "Run the tasks on this Dask scheduler (tcp://HOST:8786) through terramech's "
                  "Python package; needs --csv");
  cmd->add_option("--workers", o.workers,
                  "Run the tasks on a Dask LocalCluster of this many worker processes through "
                  "terramech's Python package; needs --csv");
  add_output_options(*cmd, o.format, o.output, app::kCampaignFormats);
  return cmd;
}

int run_campaign(const CampaignOptions& o) {
  const std::string format = output_format({o.format, o.output}, app::kCampaignFormats);
  if (!o.output.empty() && !o.inputs.csv.empty() &&
      std::filesystem::weakly_canonical(o.output) ==
          std::filesystem::weakly_canonical(o.inputs.csv)) {
    throw InputError("-o and --csv name the same file, " + one_line(o.output));
  }
  if (!o.scheduler.empty() || !o.workers.empty()) return run_on_dask(o, format);
  app::CampaignInputs inputs = o.inputs;
  inputs.task_page = format == "html" && !inputs.only.empty();  // docs/campaigns.md
  ProgressLine bar("campaign", "tasks");
  const app::CampaignRun run = app::campaign(
      inputs, [&bar](std::size_t done, std::size_t total) { bar.update(done, total); });
  bar.erase();
  emit(
      {format, o.output},
      app::rendered(run.page ? *run.page : app::campaign_document(run.campaign, run.rows, format)));
  return 0;
}

}  // namespace terramech::cli
