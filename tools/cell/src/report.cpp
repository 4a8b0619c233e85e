#include "cfik_cell/report.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace cfik::cell {
namespace {

// For a person: "n/a" where there was no sample (not the 1e9 or 0 a missing value used to read).
std::string fixed(double v, int digits) {
  if (!std::isfinite(v)) return "n/a";
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

std::string metrics_json(const RunResult& r, const std::string& indent) {
  std::ostringstream j;
  j << indent << "\"avoidance\": " << (r.avoidance ? "true" : "false") << ",\n";
  j << indent << "\"collisions\": " << r.collisions << ",\n";
  j << indent << "\"limit_violations\": " << r.limit_violations << ",\n";
  j << indent << "\"min_clearance_m\": " << json_number(r.min_clearance_m) << ",\n";
  j << indent << "\"max_ee_error_m\": " << json_number(r.max_ee_error_m) << ",\n";
  j << indent << "\"holds\": " << r.holds << ",\n";
  j << indent << "\"step_us_median\": " << json_number(r.step_us_median) << ",\n";
  j << indent << "\"step_us_max\": " << json_number(r.step_us_max) << ",\n";
  j << indent << "\"pairs\": [";
  for (std::size_t i = 0; i < r.pairs.size(); ++i) {
    const auto& p = r.pairs[i];
    j << (i ? ", " : "") << "{\"pair\": " << json_string(p.name) << ", \"min_clearance_m\": " << json_number(p.min_clearance_m)
      << ", \"t_min_s\": " << json_number(p.t_min_s) << ", \"collisions\": " << p.collision_events << "}";
  }
  j << "]";
  return j.str();
}

}  // namespace

bool write_text_file(const std::string& path, const std::string& text, std::string& error) {
  std::ofstream f(path);
  if (!f) {
    error = "cannot write " + path;
    return false;
  }
  f << text;
  f.close();
  if (!f) {
    error = "writing " + path + " failed";
    return false;
  }
  return true;
}

std::string json_number(double v, int precision) {
  if (!std::isfinite(v)) return "null";
  std::ostringstream s;
  s << std::setprecision(precision) << v;
  return s.str();
}

std::string json_string(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", u);
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

bool write_traces(const RunResult& run, const std::string& dir, std::string& error) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    error = "cannot create " + dir + ": " + ec.message();
    return false;
  }
  for (std::size_t a = 0; a < run.arm_names.size(); ++a) {
    std::ostringstream csv;
    const auto& trace = run.arm_traces[a];
    const std::size_t dof = trace.empty() ? 0 : trace.front().q.size();
    csv << "t_s";
    for (std::size_t j = 0; j < dof; ++j) csv << ",q" << j + 1;
    for (std::size_t j = 0; j < dof; ++j) csv << ",q_cmd" << j + 1;
    csv << ",ee_error_m,ee_rot_error_rad,status,iterations,step_us,max_psi,target_x,target_y,target_z,ee_x,ee_y,ee_z\n";
    for (const auto& r : trace) {
      csv << fixed(r.t_s, 4);
      for (double v : r.q) csv << "," << json_number(v, 9);
      for (double v : r.q_cmd) csv << "," << json_number(v, 9);
      csv << "," << json_number(r.ee_error_m) << "," << json_number(r.ee_rot_error_rad) << "," << r.status << "," << r.iterations << ","
          << json_number(r.step_us, 4) << "," << json_number(r.max_psi) << "," << json_number(r.p_target_W.x()) << "," << json_number(r.p_target_W.y()) << ","
          << json_number(r.p_target_W.z()) << "," << json_number(r.p_ee_W.x()) << "," << json_number(r.p_ee_W.y()) << "," << json_number(r.p_ee_W.z()) << "\n";
    }
    if (!write_text_file(dir + "/" + run.arm_names[a] + ".csv", csv.str(), error)) return false;
  }
  std::ostringstream cl;
  cl << "t_s";
  for (const auto& p : run.pairs) cl << "," << p.name;
  cl << "\n";
  for (std::size_t k = 0; k < run.times.size(); ++k) {
    cl << fixed(run.times[k], 4);
    for (double c : run.clearance[k]) cl << "," << json_number(c);
    cl << "\n";
  }
  if (!write_text_file(dir + "/clearance.csv", cl.str(), error)) return false;
  std::ostringstream st;
  st << "name,kind,x_m,y_m,r_m\n";
  for (const auto& o : run.statics) {
    for (const auto& v : o.xyr) st << o.name << "," << o.kind << "," << json_number(v.x()) << "," << json_number(v.y()) << "," << json_number(v.z()) << "\n";
  }
  if (!write_text_file(dir + "/static.csv", st.str(), error)) return false;
  std::ostringstream hu;
  hu << "t_s,human,x_m,y_m,theta_rad\n";
  for (std::size_t h = 0; h < run.human_names.size(); ++h) {
    for (std::size_t k = 0; k < run.human_placements[h].size(); ++k) {
      const auto& p = run.human_placements[h][k];
      hu << fixed(run.times[k], 4) << "," << run.human_names[h] << "," << json_number(p.x()) << "," << json_number(p.y()) << "," << json_number(p.z()) << "\n";
    }
  }
  return write_text_file(dir + "/humans.csv", hu.str(), error);
}

std::string summary_json(const RunResult& run, const RunResult* off) {
  std::ostringstream j;
  j << "{\n  \"scenario\": " << json_string(run.scenario) << ",\n  \"rate_hz\": " << json_number(run.rate_hz) << ",\n  \"duration_s\": "
    << json_number(run.duration_s) << ",\n  \"arms\": [";
  for (std::size_t i = 0; i < run.arm_names.size(); ++i) j << (i ? ", " : "") << json_string(run.arm_names[i]);
  j << "],\n" << metrics_json(run, "  ");
  if (off) j << ",\n  \"no_avoidance\": {\n" << metrics_json(*off, "    ") << "\n  }";
  j << ",\n  \"notes\": [";
  for (std::size_t i = 0; i < run.notes.size(); ++i) j << (i ? ", " : "") << json_string(run.notes[i]);
  j << "]\n}\n";
  return j.str();
}

std::string summary_markdown(const RunResult& run, const RunResult* off) {
  std::ostringstream m;
  m << "# " << run.scenario << "\n\n";
  auto list = [](const std::vector<std::string>& v) {
    std::string s;
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + v[i];
    return s;
  };
  m << run.arm_names.size() << " arm(s), " << json_number(run.duration_s) << " s at " << json_number(run.rate_hz) << " Hz, " << run.bus << ". "
    << "Clearance is the exact distance between the sphere sets (" << list(run.clearance_sets) << ") and the static shapes "
    << "at each control cycle (not between cycles), computed independently of the solver's psi";
  if (!run.clearance_ignored.empty()) m << "; not compared: " << list(run.clearance_ignored) << " (an arm's own mount)";
  m << ".\n\n";
  m << "| metric | " << (run.avoidance ? "CFIK on" : "CFIK off") << (off ? " | CFIK off (same scenario)" : "") << " |\n";
  m << "|---|---|" << (off ? "---|" : "") << "\n";
  auto row = [&](const std::string& name, auto get) {
    m << "| " << name << " | " << get(run) << (off ? " | " + get(*off) : std::string()) << " |\n";
  };
  row("collisions (must be 0)", [](const RunResult& r) { return std::to_string(r.collisions); });
  row("minimum clearance (m)", [](const RunResult& r) { return fixed(r.min_clearance_m, 4); });
  row("worst end-effector error (m)", [](const RunResult& r) { return fixed(r.max_ee_error_m, 4); });
  row("limit violations (must be 0)", [](const RunResult& r) { return std::to_string(r.limit_violations); });
  row("holds (cycles)", [](const RunResult& r) { return std::to_string(r.holds); });
  row("step time median (us)", [](const RunResult& r) { return fixed(r.step_us_median, 1); });
  row("step time max (us)", [](const RunResult& r) { return fixed(r.step_us_max, 1); });
  m << "\n## Clearance per pair\n\n| pair | min clearance (m) | at t (s) | collisions |" << (off ? " min clearance, CFIK off (m) | collisions, CFIK off |" : "")
    << "\n|---|---|---|---|" << (off ? "---|---|" : "") << "\n";
  for (std::size_t i = 0; i < run.pairs.size(); ++i) {
    const auto& p = run.pairs[i];
    m << "| " << p.name << " | " << fixed(p.min_clearance_m, 4) << " | " << fixed(p.t_min_s, 2) << " | " << p.collision_events << " |";
    if (off) m << " " << fixed(off->pairs[i].min_clearance_m, 4) << " | " << off->pairs[i].collision_events << " |";
    m << "\n";
  }
  m << "\nStep time is the control cycle's own work (read, CFIK track, write) on this machine, wall clock: "
    << "a figure, not a bound (see docs/benchmarks.md).\n";
  for (const auto& n : run.notes) m << "\nNote: " << n << "\n";
  m << "\nPlots: joints_<arm>.png, clearance.png, ee_error.png, top_view.png.\n";
  return m.str();
}

bool write_summary(const RunResult& run, const RunResult* off, const std::string& dir, std::string& error) {
  return write_text_file(dir + "/summary.json", summary_json(run, off), error) &&
         write_text_file(dir + "/summary.md", summary_markdown(run, off), error);
}

}  // namespace cfik::cell
