// mhdem: run, check and inspect scenes. Exit codes: 0 ok, 1 I/O or internal error, 2 bad input,
// 3 a run that could not reach its stated end.

#include <omp.h>
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <exception>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "build_identity.hpp"
#include "core/thread_team.hpp"
#include "io/checkpoint.hpp"
#include "io/hdf5_writer.hpp"
#include "io/result_info.hpp"
#include "mhdem/errors.hpp"
#include "mhdem/version.hpp"
#include "protocol/bond_activation.hpp"
#include "scene_setup.hpp"
#include "sim/checkpoint_state.hpp"
#include "sim/stage_runner.hpp"

namespace {

constexpr const char* kVersion = MHDEM_GIT_DESCRIBE;

constexpr const char* kMainHelp = R"(usage: mhdem <command> [options]

commands:
  run SCENE      run a scene and write its HDF5 result
  check SCENE    validate a scene (and its particle input) without running it
  info OUT.h5    summarise a result file
  bench SCENE    time the first stage of a scene for a number of steps

'mhdem <command> --help' describes each command. Exit codes: 0 ok, 1 I/O error,
2 bad input, 3 a stage that could not reach its end criterion.
)";

constexpr const char* kRunHelp =
    R"(usage: mhdem run SCENE [-o OUT.h5] [--set key.path=value]... [--threads N] [--quiet]
                 [--checkpoint-every N] [--resume] [--timings] [--min-disks-per-thread D]

Runs every stage of SCENE and writes OUT.h5 (default: <scene name>.h5 in the current
folder). The file is written as OUT.h5.partial and renamed when the run completes.
  -o, --output OUT.h5   result file
  --set key.path=value  override a scene value (repeatable), e.g. --set particles.count=800
  --threads N           OpenMP threads (default 1); results are identical for any N
  --min-disks-per-thread D
                        use a thread only for every D disks (default 1500): smaller systems
                        run faster on fewer threads than --threads (1 uses them all)
  --quiet               no progress display
  --checkpoint-every N  write OUT.h5.ckpt every N steps (= --set outputs.checkpoint_every=N)
  --resume              continue from OUT.h5.ckpt if present (same scene, config and mhdem
                        build: version and executable; the checkpoint interval may differ);
                        the result is bitwise the one of an uninterrupted run
  --timings             print the wall time spent in each part of the step (neighbours,
                        contacts, bonds, fluid, integration, recorders, output, control) and
                        store it as /summary@timing_<part>_s; the results are unchanged
)";

constexpr const char* kCheckHelp = R"(usage: mhdem check SCENE [--set key.path=value]...

Validates SCENE and its particle input; prints 'ok: ...' and exits 0, or prints one line
'FILE:LINE: key.path: expected ..., got ...' and exits 2.
)";

constexpr const char* kInfoHelp = R"(usage: mhdem info OUT.h5

Prints what a result file holds: provenance, series, snapshots and summary values.
)";

constexpr const char* kBenchHelp =
    R"(usage: mhdem bench SCENE [--steps N] [--name NAME] [--threads N] [--set key.path=value]...
                   [--min-disks-per-thread D] [--timings]

Prepares SCENE, runs its leading activate_bonds stages (untimed), applies the next stage's wall
motion and drainage and runs N steps (default 2000) without output, then prints one line:
  name=NAME threads=N particles=P particle_steps_per_s=R wall_s=S peak_rss_mb=M
--min-disks-per-thread D as for 'mhdem run'; --timings then prints the time of each part of the
step, as 'mhdem run --timings' does.
)";

struct Options {
  std::string command, target, output, name;
  std::vector<std::string> overrides;
  int threads = 1;
  long long min_disks_per_thread = mhdem::kDefaultMinDisksPerThread;
  long long steps = 2000;
  long long checkpoint_every = -1; // -1: as the scene says
  bool quiet = false, help = false, resume = false, timings = false;
};

[[noreturn]] void usage_error(const std::string& msg) {
  std::fprintf(stderr, "mhdem: %s (see 'mhdem --help')\n", msg.c_str());
  std::exit(2);
}

long long parse_count(const std::string& flag, const std::string& value, long long min) {
  try {
    std::size_t used = 0;
    const long long v = std::stoll(value, &used);
    if (used == value.size() && v >= min) return v;
  } catch (const std::exception&) {
  }
  usage_error(flag + ": expected an integer >= " + std::to_string(min) + ", got '" + value + "'");
}

Options parse(int argc, char** argv) {
  Options o;
  std::vector<std::string> args(argv + 1, argv + argc);
  for (std::size_t k = 0; k < args.size(); ++k) {
    const std::string& a = args[k];
    auto value = [&]() -> std::string {
      if (k + 1 >= args.size()) usage_error(a + ": expected a value");
      return args[++k];
    };
    if (a == "-h" || a == "--help")
      o.help = true;
    else if (a == "-o" || a == "--output")
      o.output = value();
    else if (a == "--set")
      o.overrides.push_back(value());
    else if (a.rfind("--set=", 0) == 0)
      o.overrides.push_back(a.substr(6));
    else if (a == "--threads")
      o.threads = static_cast<int>(parse_count(a, value(), 1));
    else if (a == "--min-disks-per-thread")
      o.min_disks_per_thread = parse_count(a, value(), 1);
    else if (a == "--steps")
      o.steps = parse_count(a, value(), 1);
    else if (a == "--name")
      o.name = value();
    else if (a == "--quiet")
      o.quiet = true;
    else if (a == "--checkpoint-every")
      o.checkpoint_every = parse_count(a, value(), 0);
    else if (a == "--resume")
      o.resume = true;
    else if (a == "--timings")
      o.timings = true;
    else if (a == "--version") {
      std::printf("mhdem %s\n", kVersion);
      std::exit(0);
    } else if (!a.empty() && a[0] == '-')
      usage_error("unknown option '" + a + "'");
    else if (o.command.empty())
      o.command = a;
    else if (o.target.empty())
      o.target = a;
    else
      usage_error("unexpected argument '" + a + "'");
  }
  return o;
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

std::string host_name() {
  char buf[256] = {};
  gethostname(buf, sizeof buf - 1);
  return buf;
}

std::string command_line(int argc, char** argv) {
  std::string s = argv[0];
  for (int k = 1; k < argc; ++k) {
    s += ' ';
    s += argv[k];
  }
  return s;
}

// User + system time of every thread of the process so far [s].
double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// The --timings table on stdout.
void print_timings(const mhdem::StepTimings& t, double wall) {
  const auto steps = static_cast<long long>(t.steps()); // this process's (a resume: since then)
  std::printf("timings: %lld steps, %.3f s wall, %.3g s per step\n", steps, wall,
              steps > 0 ? wall / static_cast<double>(steps) : 0.0);
  for (std::size_t k = 0; k < mhdem::kStepPhaseNames.size(); ++k) {
    const auto phase = static_cast<mhdem::StepPhase>(k);
    std::printf("  %-12s %10.3f s %6.1f %%\n", std::string(mhdem::kStepPhaseNames[k]).c_str(),
                t.seconds(phase), wall > 0.0 ? 100.0 * t.seconds(phase) / wall : 0.0);
  }
  std::printf("  %-12s %10.3f s %6.1f %%\n", "(total)", t.total(),
              wall > 0.0 ? 100.0 * t.total() / wall : 0.0);
}

// The --timings table on stdout and as /summary@timing_<part>_s (+ timing_total_s, the sum).
void report_timings(const mhdem::StepTimings& t, double wall, mhdem::io::Hdf5Writer& writer) {
  print_timings(t, wall);
  for (std::size_t k = 0; k < mhdem::kStepPhaseNames.size(); ++k) {
    const std::string name(mhdem::kStepPhaseNames[k]);
    writer.set_summary("timing_" + name + "_s", t.seconds(static_cast<mhdem::StepPhase>(k)));
  }
  writer.set_summary("timing_total_s", t.total());
}

int cmd_check(const Options& o) {
  const auto run = mhdem::app::prepare_run(o.target, o.overrides);
  std::printf("ok: %s: %zu disks, %zu stages, time step %.4g s\n", o.target.c_str(),
              run.particles.size(), run.loaded.scene.stages.size(), run.simulation->time_step());
  return 0;
}

int cmd_run(const Options& o, int argc, char** argv) {
  omp_set_num_threads(o.threads);
  mhdem::set_min_disks_per_thread(o.min_disks_per_thread);
  std::vector<std::string> overrides = o.overrides;
  if (o.checkpoint_every >= 0)
    overrides.push_back("outputs.checkpoint_every=" + std::to_string(o.checkpoint_every));
  auto run = mhdem::app::prepare_run(o.target, overrides);
  const mhdem::Scene& scene = run.loaded.scene;
  const std::string out = o.output.empty() ? scene.name + ".h5" : o.output;
  const std::string ckpt = out + ".ckpt";
  std::optional<mhdem::io::CheckpointFile> resume;
  // Read once (the executable's bytes), only by runs that write or read checkpoints.
  const std::string identity = o.resume || scene.outputs.checkpoint_every > 0
                                   ? mhdem::app::build_identity(kVersion)
                                   : std::string();
  if (o.resume) {
    std::error_code ec;
    if (std::filesystem::exists(ckpt, ec)) {
      resume = mhdem::io::read_checkpoint(ckpt);
      if (!mhdem::app::identifies_a_binary(identity))
        throw mhdem::ConfigError(ckpt + ": cannot check which build wrote it (this "
                                        "executable could not be read from /proc/self/exe); run "
                                        "without --resume");
      if (resume->code_version != identity)
        throw mhdem::ConfigError(ckpt + ": expected a checkpoint of mhdem " + identity +
                                 ", got one of mhdem " + resume->code_version +
                                 "; resume it with the executable that wrote it, or run "
                                 "without --resume");
      if (resume->config != run.resume_config)
        throw mhdem::ConfigError(ckpt + ": expected a checkpoint of this scene and config (" +
                                 o.target +
                                 " with these --set values), got one of a different config");
    } else if (!o.quiet) {
      std::fprintf(stderr, "mhdem: no checkpoint %s: starting from the beginning\n", ckpt.c_str());
    }
  }
  mhdem::Provenance prov{kVersion,
                         scene.seed,
                         o.threads,
                         utc_now(),
                         host_name(),
                         std::filesystem::absolute(o.target).string(),
                         command_line(argc, argv),
                         o.min_disks_per_thread};
  mhdem::io::Hdf5Writer writer(out);
  writer.begin(run.resolved_yaml, prov, mhdem::series_channels(scene));
  // With checkpoints the output so far is journalled, so that each checkpoint holds it.
  const std::int64_t every = scene.outputs.checkpoint_every;
  mhdem::JournalSink sink(writer, every > 0);
  mhdem::CheckpointControl checkpoints;
  checkpoints.every = every;
  checkpoints.write = [&](const std::string& state) {
    mhdem::io::write_checkpoint(ckpt, {identity, run.resume_config, state, sink.journal()});
  };
  if (resume) {
    sink.replay(resume->journal);
    checkpoints.resume = &resume->state;
    if (!o.quiet) std::fprintf(stderr, "mhdem: resuming from %s\n", ckpt.c_str());
  }
  mhdem::Progress progress(!o.quiet);
  const double cpu0 = process_cpu_seconds();
  const auto start = std::chrono::steady_clock::now();
  if (o.timings) run.simulation->timings.enable();
  mhdem::run_stages(scene, *run.simulation, sink, progress, checkpoints);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  writer.set_summary("wall_s", wall);
  writer.set_summary("cpu_s", process_cpu_seconds() - cpu0);
  if (o.timings) report_timings(run.simulation->timings, wall, writer);
  writer.finish();
  // OUT.h5 is complete: the checkpoint of this run is no longer needed.
  std::error_code ec;
  std::filesystem::remove(ckpt, ec);
  if (!o.quiet)
    std::fprintf(stderr, "mhdem: wrote %s (%lld steps, %.1f s)\n", out.c_str(),
                 static_cast<long long>(run.simulation->step_count), wall);
  return 0;
}

int cmd_bench(const Options& o) {
  omp_set_num_threads(o.threads);
  mhdem::set_min_disks_per_thread(o.min_disks_per_thread);
  auto run = mhdem::app::prepare_run(o.target, o.overrides);
  mhdem::Simulation& sim = *run.simulation;
  // Set-up stages that take no steps (activate_bonds) run untimed; the next stage is timed.
  const std::vector<mhdem::Stage>& stages = run.loaded.scene.stages;
  std::size_t timed = 0;
  for (; timed + 1 < stages.size() && stages[timed].kind == mhdem::StageKind::activate_bonds;
       ++timed)
    mhdem::protocol::activate_bonds(run.loaded.scene, stages[timed], sim);
  const mhdem::Stage& first = stages[timed];
  if (first.kind == mhdem::StageKind::move_walls) sim.walls.velocity = first.wall_velocity;
  sim.set_local_damping(first.local_damping);
  if (first.drainage != mhdem::Stage::Drainage::automatic)
    sim.set_drained(first.drainage == mhdem::Stage::Drainage::drained);
  sim.step(); // first touch of every array outside the timing
  if (o.timings) sim.timings.enable();
  const auto start = std::chrono::steady_clock::now();
  sim.advance(o.steps);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double n = static_cast<double>(sim.particles.size());
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  std::printf("name=%s threads=%d particles=%zu particle_steps_per_s=%.4g wall_s=%.3f "
              "peak_rss_mb=%.1f\n",
              o.name.empty() ? run.loaded.scene.name.c_str() : o.name.c_str(), o.threads,
              sim.particles.size(), n * static_cast<double>(o.steps) / wall, wall,
              static_cast<double>(usage.ru_maxrss) / 1024.0);
  if (o.timings) print_timings(sim.timings, wall); // after the one line scripts read
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  const char* help = o.command == "run"     ? kRunHelp
                     : o.command == "check" ? kCheckHelp
                     : o.command == "info"  ? kInfoHelp
                     : o.command == "bench" ? kBenchHelp
                                            : nullptr;
  if (o.command.empty() || (o.help && !help)) {
    std::fputs(kMainHelp, o.command.empty() && !o.help ? stderr : stdout);
    return o.command.empty() && !o.help ? 2 : 0;
  }
  if (!help) usage_error("unknown command '" + o.command + "'");
  if (o.help) {
    std::fputs(help, stdout);
    return 0;
  }
  if (o.target.empty()) usage_error(o.command + ": expected a file argument");
  try {
    if (o.command == "check") return cmd_check(o);
    if (o.command == "run") return cmd_run(o, argc, argv);
    if (o.command == "bench") return cmd_bench(o);
    std::fputs(mhdem::io::describe_result(o.target).c_str(), stdout);
    return 0;
  } catch (const mhdem::ConfigError& e) {
    std::fprintf(stderr, "mhdem: %s\n", e.what());
    return 2;
  } catch (const mhdem::RunError& e) {
    std::fprintf(stderr, "mhdem: run failed: %s\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mhdem: error: %s\n", e.what());
    return 1;
  }
}
