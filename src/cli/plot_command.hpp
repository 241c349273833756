// PREPARE file and plots on the command line: `csmp run DECK --plot DIR`,
// `csmp plot FILE.prep DIR` (docs/output.md §5-6).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "plot/plot.hpp"

namespace csmp::cli {

struct PlotArgs {
  std::string dir;                  ///< --plot DIR (run) or the folder argument (plot)
  std::vector<std::string> xy;      ///< --xy X,Y, as given
  std::string gnuplot = "gnuplot";  ///< --gnuplot PROGRAM
};

/// The deck's file name without folder and extension ("program1").
std::string DeckStem(const std::string& deck);

/// Where the PREPARE file goes: --prepare FILE, else `<-o FILE>.prep`, else
/// `<deck stem>.prep` in the current folder.
std::string PreparePath(const std::string& given, const std::string& output,
                        const std::string& deck);

/// The --xy requests, upper-cased; nullopt after a malformed one (printed).
std::optional<std::vector<plot::XYRequest>> ParseXy(const std::vector<std::string>& args);

/// Draws the figures of `data` into args.dir; prints the errors; returns the exit code.
int DrawPlots(const plot::PlotData& data, const PlotArgs& args);

/// `csmp plot FILE DIR`: the figures of a PREPARE file.
int PlotFile(const std::string& file, const PlotArgs& args);

}  // namespace csmp::cli
