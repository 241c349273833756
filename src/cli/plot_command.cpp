// Plot commands: takes the collected runs or a PREPARE file and the --xy
// requests, gives the figures in a folder and the messages on stderr.
#include "cli/plot_command.hpp"

#include <cctype>
#include <iostream>

#include "cli/exit_codes.hpp"
#include "cli/read_file.hpp"
#include "cli/text.hpp"

namespace csmp::cli {

namespace {

void Print(const DiagnosticSink& diag, const SourceSet& sources) {
  for (const Diagnostic& d : diag.diagnostics()) std::cerr << Render(d, sources);
}

}  // namespace

std::string DeckStem(const std::string& deck) {
  if (deck == "-") return "stdin";
  std::string name =
      deck.substr(deck.find_last_of('/') == std::string::npos ? 0 : deck.find_last_of('/') + 1);
  std::size_t dot = name.find_last_of('.');
  if (dot != std::string::npos && dot > 0) name.resize(dot);
  return name.empty() ? "csmp" : name;
}

std::string PreparePath(const std::string& given, const std::string& output,
                        const std::string& deck) {
  if (!given.empty()) return given;
  if (!output.empty()) return output + ".prep";
  return DeckStem(deck) + ".prep";
}

std::optional<std::vector<plot::XYRequest>> ParseXy(const std::vector<std::string>& args) {
  std::vector<plot::XYRequest> xy;
  for (const std::string& s : args) {
    std::vector<std::string> parts;
    for (std::size_t from = 0;;) {
      std::size_t comma = s.find(',', from);
      parts.push_back(Upper(s.substr(from, comma - from)));
      if (comma == std::string::npos) break;
      from = comma + 1;
    }
    const bool equal = parts.size() == 3 && parts[2] == "EQUAL";
    if ((parts.size() != 2 && !equal) || parts[0].empty() || parts[1].empty()) {
      std::cerr << "csmp: error: --xy expects X,Y (two variable names) or X,Y,EQUAL (the same "
                   "scale on both axes), got '"
                << s << "'\n";
      return std::nullopt;
    }
    xy.push_back({parts[0], parts[1], equal});
  }
  return xy;
}

int DrawPlots(const plot::PlotData& data, const PlotArgs& args) {
  std::optional<std::vector<plot::XYRequest>> xy = ParseXy(args.xy);
  if (!xy) return kExitUsage;
  SourceSet sources;
  DiagnosticSink diag;
  std::vector<plot::Figure> figures = plot::PlanFigures(data, *xy, diag);
  if (diag.has_errors()) {
    Print(diag, sources);
    return kExitUsage;
  }
  std::optional<plot::WriteResult> r =
      plot::WritePlots(data, figures, args.dir, args.gnuplot, diag);
  Print(diag, sources);
  return r ? kExitOk : kExitPlotFailed;
}

int PlotFile(const std::string& file, const PlotArgs& args) {
  std::string why;
  std::optional<std::string> text = ReadWholeFile(file, why);
  if (!text) {
    std::cerr << "csmp: error: cannot read '" << file << "': " << why << "\n";
    return kExitIoError;
  }
  SourceSet sources;
  DiagnosticSink diag;
  // A deck or a table given by mistake: one clear line, not its first odd line.
  if (text->rfind("# csmp PREPARE file", 0) != 0) {
    std::cerr << file
              << ": error: not a PREPARE file (csmp run writes one for a deck with "
                 "PREPARE cards; its first line is '# csmp PREPARE file ...')\n";
    return kExitDeckError;
  }
  uint32_t id = sources.Add(SourceFile(file, std::move(*text)));
  std::optional<plot::PlotData> data = plot::ReadPrepareFile(sources, id, diag);
  Print(diag, sources);
  if (!data) return kExitDeckError;
  return DrawPlots(*data, args);
}

}  // namespace csmp::cli
