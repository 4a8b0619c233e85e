// cfik_run SCENARIO --out DIR [--no-avoidance] [--no-plots]
// Runs a scenario file on the loopback HAL and writes its report folder: a CSV trace per arm,
// clearance.csv, humans.csv, summary.json, summary.md and PNG plots. Unless --no-avoidance is
// given, the same scenario is also run with CFIK off (into DIR/no_avoidance/) and the summary
// shows both side by side.
// Exit status: 0 ok, 1 the run had a collision or a limit violation, 2 bad arguments or
// scenario file, 3 I/O or plotting failure.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include "cfik_cell/cell.hpp"
#include "cfik_cell/plots.hpp"
#include "cfik_cell/report.hpp"
#include "cfik_cell/scenario.hpp"

namespace {

int usage() {
  std::cerr << "usage: cfik_run SCENARIO.yaml --out DIR [--no-avoidance] [--no-plots]\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string scenario_path, out;
  bool avoidance = true, plots = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc) {
      out = argv[++i];
    } else if (a == "--no-avoidance") {
      avoidance = false;
    } else if (a == "--no-plots") {
      plots = false;
    } else if (!a.empty() && a[0] != '-' && scenario_path.empty()) {
      scenario_path = a;
    } else {
      return usage();
    }
  }
  if (scenario_path.empty() || out.empty()) return usage();

  std::string error;
  const auto scenario = cfik::cell::load_scenario(scenario_path, error);
  if (!scenario) {
    std::cerr << "cfik_run: " << error << "\n";
    return 2;
  }
  auto progress = [&](const char* label) {
    return [&, label](double t) {
      std::fprintf(stderr, "\r[%s%s] t = %5.1f / %.1f s", scenario->name.c_str(), label, t, scenario->duration_s);
      std::fflush(stderr);
    };
  };
  const cfik::cell::RunResult run = cfik::cell::run_cell(*scenario, avoidance, progress(avoidance ? "" : ", CFIK off"));
  std::fprintf(stderr, "\n");
  cfik::cell::RunResult off;
  if (avoidance) {
    off = cfik::cell::run_cell(*scenario, false, progress(", CFIK off"));
    std::fprintf(stderr, "\n");
  }
  // A CFIK-off comparison left by an earlier run into the same folder is not this run's.
  if (!avoidance) {
    std::error_code ec;
    std::filesystem::remove_all(out + "/no_avoidance", ec);
    if (ec) {
      std::cerr << "cfik_run: cannot remove the earlier " << out << "/no_avoidance: " << ec.message() << "\n";
      return 3;
    }
  }
  if (!cfik::cell::write_traces(run, out, error) || (avoidance && !cfik::cell::write_traces(off, out + "/no_avoidance", error)) ||
      !cfik::cell::write_summary(run, avoidance ? &off : nullptr, out, error)) {
    std::cerr << "cfik_run: " << error << "\n";
    return 3;
  }
  std::cout << cfik::cell::summary_markdown(run, avoidance ? &off : nullptr);
  std::cout << "\nreport: " << out << "/summary.md\n";
  if (plots && !cfik::cell::draw_plots(out, error)) {
    std::cerr << "cfik_run: " << error << "\n";
    return 3;
  }
  return (run.collisions == 0 && run.limit_violations == 0) ? 0 : 1;
}
