#pragma once
// Runs the plotting script (scripts/infosched_plot.py, matplotlib from Debian)
// with Debian's python3. The script is found through INFOSCHED_PLOT_SCRIPT, then
// next to the installed program (share/infosched), then in the source tree.

#include <string>
#include <vector>

namespace infosched::cli {

// Returns the script's exit status (127 if no script or interpreter is found).
int run_plot_script(const std::vector<std::string>& arguments);

}  // namespace infosched::cli
