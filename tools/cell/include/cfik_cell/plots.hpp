// Draws a report folder's PNG plots with tools/plot/plot_run.py. Not real-time code.
#pragma once

#include <string>

namespace cfik::cell {

/// The Python that draws the plots: $CFIK_PYTHON, else Debian's /usr/bin/python3 (which
/// python3-matplotlib serves), else python3 on PATH.
std::string plot_python();

/// Runs `plot_python() tools/plot/plot_run.py dir` (started directly, no shell, so dir is never
/// interpreted) and waits for it. False, with error set, when it could not start or failed.
bool draw_plots(const std::string& dir, std::string& error);

}  // namespace cfik::cell
