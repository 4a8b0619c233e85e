// Writes a run's report folder: per-arm CSV traces, clearance.csv, humans.csv, static.csv
// (top-view outlines of the static obstacles), summary.json and summary.md (with the CFIK-off
// run side by side when given). Plots are drawn by
// tools/plot/plot_run.py from these files. Not real-time code.
#pragma once

#include <string>

#include "cfik_cell/cell.hpp"

namespace cfik::cell {

/// Writes the traces of `run` into dir (created if needed). Returns false and sets error on I/O failure.
bool write_traces(const RunResult& run, const std::string& dir, std::string& error);

/// The summary as JSON; `off` (may be null) is the same scenario with avoidance off.
std::string summary_json(const RunResult& run, const RunResult* off);

/// The summary as Markdown for a person.
std::string summary_markdown(const RunResult& run, const RunResult* off);

/// Writes summary.json and summary.md into dir.
bool write_summary(const RunResult& run, const RunResult* off, const std::string& dir, std::string& error);

/// Writes text to path (replacing it). False, with error set ("cannot write PATH" or "writing
/// PATH failed"), when it cannot be opened or written whole.
bool write_text_file(const std::string& path, const std::string& text, std::string& error);

/// v as a JSON number with `precision` significant digits; `null` when it is not finite (no
/// sample, such as the clearance of a scenario without pairs).
std::string json_number(double v, int precision = 6);

/// s as a JSON string literal, quotes and control characters escaped.
std::string json_string(const std::string& s);

}  // namespace cfik::cell
