// Takes: a JacobianPattern and the model (OdeSystem::Tangents, Derivatives).
// Gives: METHOD STIFF's Jacobian values in compressed sparse columns (jacobian.hpp).
#include "solve/jacobian.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cfloat>
#include <cmath>

namespace csmp::solve {

using Dense = std::vector<std::vector<double>>;  // [row][column]

JacobianBuilder::JacobianBuilder(const JacobianPattern& pattern, size_t n)
    : n_(n), pattern_(pattern) {
  pattern_.rows.resize(n);
  pattern_.dq.resize(n, 0);
  start_.assign(1, 0);
  for (size_t j = 0; j < n; ++j) {
    std::vector<int32_t> col = pattern_.rows[j];
    // The diagonal always: CVODE forms I - gamma J in the same structure.
    auto at = std::lower_bound(col.begin(), col.end(), static_cast<int32_t>(j));
    if (at == col.end() || *at != static_cast<int32_t>(j)) col.insert(at, static_cast<int32_t>(j));
    for (int32_t i : col) rows_.push_back(i);
    start_.push_back(static_cast<int64_t>(rows_.size()));
    if (pattern_.dq[j] != 0) ++dq_columns_;
  }
  values_.assign(rows_.size(), 0.0);
  colour_.assign(n, -1);
  std::vector<int32_t> exact = Colour(0, exact_colours_), dq = Colour(1, dq_colours_);
  for (size_t j = 0; j < n; ++j) colour_[j] = pattern_.dq[j] != 0 ? dq[j] : exact[j];
}

double JacobianBuilder::density() const {
  const auto n = static_cast<double>(n_);
  return n_ == 0 ? 1.0 : static_cast<double>(rows_.size()) / (n * n);
}

std::string JacobianBuilder::Describe() const {
  const auto sweeps = (static_cast<size_t>(exact_colours_) + kJacobianLanes - 1) / kJacobianLanes;
  std::string s = fmt::format("{} nonzeros of {}x{}, {} colours ({} tangent sweeps)", rows_.size(),
                              n_, n_, exact_colours_, sweeps);
  if (dq_columns_ != 0)
    s += fmt::format(", {} columns by difference quotients ({} evaluations)", dq_columns_,
                     dq_colours_);
  return s;
}

bool JacobianBuilder::Same(const JacobianPattern& pattern) const {
  if (pattern.rows.size() != n_ || pattern.dq.size() != n_) return false;
  return pattern.rows == pattern_.rows && pattern.dq == pattern_.dq;
}

// Greedy distance-2 colouring: a column takes the smallest colour no column sharing a
// row with it has (Curtis, Powell and Reid's grouping of structurally orthogonal columns).
std::vector<int32_t> JacobianBuilder::Colour(uint8_t dq, int32_t& count) const {
  std::vector<int32_t> colour(n_, -1);
  std::vector<std::vector<int32_t>> cols_of_row(n_);
  for (size_t j = 0; j < n_; ++j) {
    if ((pattern_.dq[j] != 0) != (dq != 0)) continue;
    for (int64_t p = start_[j]; p < start_[j + 1]; ++p)
      cols_of_row[static_cast<size_t>(rows_[static_cast<size_t>(p)])].push_back(
          static_cast<int32_t>(j));
  }
  std::vector<size_t> taken_by(1, n_);  // per colour: the last column that ruled it out
  count = 0;
  for (size_t j = 0; j < n_; ++j) {
    if ((pattern_.dq[j] != 0) != (dq != 0)) continue;
    for (int64_t p = start_[j]; p < start_[j + 1]; ++p) {
      for (int32_t k : cols_of_row[static_cast<size_t>(rows_[static_cast<size_t>(p)])]) {
        const int32_t c = colour[static_cast<size_t>(k)];
        if (c >= 0) taken_by[static_cast<size_t>(c)] = j;
      }
    }
    int32_t c = 0;
    while (static_cast<size_t>(c) < taken_by.size() && taken_by[static_cast<size_t>(c)] == j) ++c;
    colour[j] = c;
    if (c == count) {
      ++count;
      taken_by.resize(static_cast<size_t>(count) + 1, n_);
    }
  }
  return colour;
}

bool JacobianBuilder::Evaluate(OdeSystem& system, double t, const double* y, const double* fy,
                               const double* ewt, double h, long& rhs_evals) {
  if (exact_colours_ > 0 && !ExactColumns(system, t, y)) return false;
  if (dq_colours_ > 0 && !DqColumns(system, t, y, fy, ewt, h, rhs_evals)) return false;
  // A derivative infinite or undefined at this very point (SQRT at 0, a pole): that
  // column by a difference quotient, as CVODE would have formed it.
  for (size_t j = 0; j < n_; ++j) {
    if (pattern_.dq[j] != 0) continue;
    for (int64_t p = start_[j]; p < start_[j + 1]; ++p) {
      if (std::isfinite(values_[static_cast<size_t>(p)])) continue;
      if (!Perturb({j}, system, t, y, fy, ewt, h, rhs_evals)) return false;
      break;
    }
  }
  return true;
}

// The exact columns: per sweep up to kJacobianLanes colours, each seeded with the sum of
// its columns' unit vectors; a row of a column is that column's alone within its colour.
bool JacobianBuilder::ExactColumns(OdeSystem& system, double t, const double* y) {
  for (int32_t first = 0; first < exact_colours_; first += static_cast<int32_t>(kJacobianLanes)) {
    const size_t lanes = std::min(kJacobianLanes, static_cast<size_t>(exact_colours_ - first));
    seeds_.assign(n_ * lanes, 0.0);
    out_.assign(n_ * lanes, 0.0);
    auto lane_of = [&](size_t j) -> long {
      if (pattern_.dq[j] != 0) return -1;
      const long k = colour_[j] - first;
      return k >= 0 && static_cast<size_t>(k) < lanes ? k : -1;
    };
    for (size_t j = 0; j < n_; ++j) {
      const long k = lane_of(j);
      if (k >= 0) seeds_[j * lanes + static_cast<size_t>(k)] = 1.0;
    }
    if (!system.Tangents(t, y, lanes, seeds_.data(), out_.data())) return false;
    for (size_t j = 0; j < n_; ++j) {
      const long k = lane_of(j);
      if (k < 0) continue;
      for (int64_t p = start_[j]; p < start_[j + 1]; ++p) {
        const auto i = static_cast<size_t>(rows_[static_cast<size_t>(p)]);
        values_[static_cast<size_t>(p)] = out_[i * lanes + static_cast<size_t>(k)];
      }
    }
  }
  return true;
}

// The columns of blocks that are not differentiated: forward difference quotients, the
// columns of one colour perturbed together.
bool JacobianBuilder::DqColumns(OdeSystem& system, double t, const double* y, const double* fy,
                                const double* ewt, double h, long& rhs_evals) {
  std::vector<size_t> cols;
  for (int32_t c = 0; c < dq_colours_; ++c) {
    cols.clear();
    for (size_t j = 0; j < n_; ++j)
      if (pattern_.dq[j] != 0 && colour_[j] == c) cols.push_back(j);
    if (!Perturb(cols, system, t, y, fy, ewt, h, rhs_evals)) return false;
  }
  return true;
}

// The increment is CVODE's rule for its own difference quotients (SUNDIALS CVODE guide,
// "Dense difference-quotient Jacobian"): max(sqrt(eps) |y_j|, minimum / w_j) with
// minimum = 1000 |h| eps n |f|_w (here CSMP's max norm).
bool JacobianBuilder::Perturb(const std::vector<size_t>& cols, OdeSystem& system, double t,
                              const double* y, const double* fy, const double* ewt, double h,
                              long& rhs_evals) {
  double fnorm = 0;
  for (size_t i = 0; i < n_; ++i) fnorm = std::fmax(fnorm, std::fabs(fy[i] * ewt[i]));
  const double srur = std::sqrt(DBL_EPSILON);
  const double min_inc =
      fnorm != 0 ? 1000 * std::fabs(h) * DBL_EPSILON * static_cast<double>(n_) * fnorm : 1.0;
  work_.assign(y, y + n_);
  inc_.assign(n_, 0.0);
  fwork_.resize(n_);
  for (size_t j : cols) {
    work_[j] += std::fmax(srur * std::fabs(y[j]), min_inc / ewt[j]);
    inc_[j] = work_[j] - y[j];  // the increment actually represented
  }
  ++rhs_evals;
  if (!system.Derivatives(t, work_.data(), fwork_.data())) return false;
  for (size_t j : cols) {
    for (int64_t p = start_[j]; p < start_[j + 1]; ++p) {
      const auto i = static_cast<size_t>(rows_[static_cast<size_t>(p)]);
      values_[static_cast<size_t>(p)] = (fwork_[i] - fy[i]) / inc_[j];
    }
  }
  return true;
}

// Central differences are a reference only where the model is smooth across the
// stencil: an entry whose forward and backward quotients disagree (a switch or a kink
// between y - h and y + h, an infinite slope) or whose central quotient changes with the
// increment beyond roundoff (a kink in the slope, as V*ABS(V) at 0, where the central
// quotient is off by O(h)) is skipped and counted.
bool JacobianBuilder::Check(OdeSystem& system, double t, const double* y, const double* ewt,
                            Stats& stats) {
  (void)ewt;
  const double step = std::cbrt(DBL_EPSILON);
  std::vector<double> base(n_), plus(n_), minus(n_), yw(y, y + n_);
  if (!system.Derivatives(t, y, base.data())) return false;
  Dense central(n_, std::vector<double>(n_, 0.0)), split(n_, std::vector<double>(n_, 0.0));
  Dense change(n_, std::vector<double>(n_, 0.0));
  for (size_t j = 0; j < n_; ++j) {
    for (int pass = 0; pass < 2; ++pass) {
      const double inc = (pass == 0 ? step : step / 4) * std::fmax(std::fabs(y[j]), 1.0);
      yw[j] = y[j] + inc;
      const double up = yw[j] - y[j];
      if (!system.Derivatives(t, yw.data(), plus.data())) return false;
      yw[j] = y[j] - inc;
      const double down = y[j] - yw[j];
      if (!system.Derivatives(t, yw.data(), minus.data())) return false;
      yw[j] = y[j];
      for (size_t i = 0; i < n_; ++i) {
        const double c = (plus[i] - minus[i]) / (up + down);
        if (pass == 0) {
          central[i][j] = c;
          split[i][j] = std::fabs((plus[i] - base[i]) / up - (base[i] - minus[i]) / down);
        } else {
          change[i][j] = std::fabs(c - central[i][j]);
        }
      }
    }
  }
  Dense exact(n_, std::vector<double>(n_, 0.0));
  for (size_t j = 0; j < n_; ++j)
    for (int64_t p = start_[j]; p < start_[j + 1]; ++p)
      exact[static_cast<size_t>(rows_[static_cast<size_t>(p)])][j] =
          values_[static_cast<size_t>(p)];
  for (size_t i = 0; i < n_; ++i) {
    double row = 0;
    for (size_t j = 0; j < n_; ++j) row = std::fmax(row, std::fabs(central[i][j]));
    for (size_t j = 0; j < n_; ++j) {
      const double e = exact[i][j], c = central[i][j];
      const double scale =
          std::fmax(std::fmax(std::fabs(e), std::fabs(c)), std::fmax(1e-6 * row, 1e-300));
      // The quotients' own scale: a huge exact slope must not excuse a split stencil.
      const double fd_scale =
          std::fmax(std::fmax(std::fabs(c), 0.5 * split[i][j]), std::fmax(1e-6 * row, 1e-300));
      if (split[i][j] > 1e-2 * fd_scale || change[i][j] > 1e-5 * fd_scale) {
        ++stats.check_skipped;
        continue;
      }
      const double dev = std::fabs(e - c) / scale;
      if (dev > stats.check_deviation) {
        stats.check_deviation = dev;
        stats.check_row = static_cast<int>(i);
        stats.check_column = static_cast<int>(j);
        stats.check_time = t;
      }
    }
  }
  return true;
}

}  // namespace csmp::solve
