// The sweep options read and checked before the deck (see sweep_options.hpp).
#include "cli/sweep_options.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cstdlib>

#include "base/cpus.hpp"
#include "cli/text.hpp"

namespace csmp::cli {

namespace {

bool ReadWhole(const std::string& text, uint64_t& v) {
  std::string t = Trim(text);
  if (t.empty()) return false;
  auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  return ec == std::errc() && end == t.data() + t.size();
}

}  // namespace

bool SummaryIsJson(const std::string& path) {
  return path.size() >= 5 && Upper(path.substr(path.size() - 5)) == ".JSON";
}

bool ReadSweepArgs(const SweepArgs& args, sweep::Request& request, int& jobs,
                   DiagnosticSink& diag) {
  bool ok = true;
  for (const std::string& s : args.sweeps) {
    sweep::Axis a;
    if (sweep::ParseAxis("--sweep", s, a, diag))
      request.sweeps.push_back(std::move(a));
    else
      ok = false;
  }
  for (const std::string& s : args.zips) {
    sweep::Axis a;
    if (sweep::ParseAxis("--zip", s, a, diag))
      request.zips.push_back(std::move(a));
    else
      ok = false;
  }
  for (const std::string& s : args.dists) {
    sweep::Distribution d;
    if (sweep::ParseDistribution(s, d, diag))
      request.dists.push_back(std::move(d));
    else
      ok = false;
  }
  uint64_t v = 0;
  if (!args.samples.empty()) {
    if (!ReadWhole(args.samples, v) || v < 1 || v > 1000000000) {
      diag.Error({}, fmt::format("--samples expects a whole number from 1 to 10^9, got '{}'",
                                 args.samples));
      ok = false;
    }
    request.samples = static_cast<size_t>(v);
    if (args.dists.empty()) {
      diag.Error({},
                 "--samples N needs at least one --dist NAME=uniform(A,B) (or normal, "
                 "lognormal, triangular): the names to sample");
      ok = false;
    }
  } else if (!args.dists.empty()) {
    diag.Error({}, "--dist needs --samples N: the number of points to draw");
    ok = false;
  }
  if (!args.seed.empty()) {
    if (!ReadWhole(args.seed, v)) {
      diag.Error(
          {}, fmt::format("--seed expects a whole number from 0 to 2^64-1, got '{}'", args.seed));
      ok = false;
    }
    request.seed = v;
    if (args.samples.empty()) {
      diag.Error({}, "--seed goes with --samples N");
      ok = false;
    }
  }
  if (!args.design.empty()) {
    std::string d = Upper(Trim(args.design));
    if (d == "LHS") {
      request.design = sweep::Design::kLhs;
    } else if (d != "RANDOM") {
      diag.Error({}, fmt::format("--design expects random or lhs, got '{}'", args.design));
      ok = false;
    }
    if (args.samples.empty()) {
      diag.Error({}, "--design goes with --samples N");
      ok = false;
    }
  }
  if (!args.runs.empty()) {
    sweep::RunRanges r;
    if (sweep::ParseRuns(args.runs, r, diag))
      request.runs = std::move(r);
    else
      ok = false;
  }
  if (!args.shard.empty()) {
    sweep::Shard s;
    if (sweep::ParseShard(
            args.shard, [](const char* name) { return std::getenv(name); }, s, diag))
      request.shard = s;
    else
      ok = false;
  }
  if (args.summary_only && args.summary.empty()) {
    diag.Error({}, "--summary-only needs --summary FILE: the runs would print nothing");
    ok = false;
  }
  jobs = UsableCpus();
  if (!args.jobs.empty()) {
    if (!ReadWhole(args.jobs, v) || v < 1 || v > 1024) {
      diag.Error({},
                 fmt::format("--jobs expects a whole number from 1 to 1024, got '{}'", args.jobs));
      ok = false;
    }
    jobs = static_cast<int>(v);
  }
  return ok;
}

}  // namespace csmp::cli
