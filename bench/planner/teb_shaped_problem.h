// A synthetic problem with the *structure* of the joint band optimisation, for the solver
// benchmarks: robot + h humans x N poses on one shared time grid (one dt per interval, shared
// by every band), the real terms' block lists (velocity: p_i, p_i+1, dt_i; acceleration:
// p_i..p_i+2, dt_i, dt_i+1; kinematics: p_i, p_i+1; via-point and obstacle: p_i; time: dt_i;
// human-robot safety: r_i, h_i; ttc/directional: r_i, r_i+1, h_i, h_i+1, dt_i; human-human
// safety: h_i, k_i for every pair). The residuals are smooth non-linear stand-ins
// r = A x + 0.1 sin(B x) - c with fixed random A, B, c: the real terms are on the terms branch,
// and the linear solver's cost depends on the pattern and the conditioning, not on which
// formula produced the values.
#pragma once

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "planner/solver/problem.h"

namespace coopnav::planner::bench {

class SmoothStandInTerm final : public Term {
 public:
  SmoothStandInTerm(std::vector<int> sizes, int residual_dim, std::mt19937& rng)
      : sizes_(std::move(sizes)), nr_(residual_dim) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int s : sizes_) total_ += s;
    a_.resize(nr_ * total_);
    b_.resize(nr_ * total_);
    c_.resize(nr_);
    for (double& v : a_) v = u(rng);
    for (double& v : b_) v = u(rng);
    for (double& v : c_) v = u(rng);
  }
  int residual_dim() const override { return nr_; }
  int num_blocks() const override { return static_cast<int>(sizes_.size()); }
  const int* block_sizes() const override { return sizes_.data(); }
  bool Evaluate(const double* const* p, double* r, double** j) const override {
    for (int k = 0; k < nr_; ++k) {
      double lin = -c_[k];
      double arg = 0.0;
      int col = 0;
      for (size_t b = 0; b < sizes_.size(); ++b) {
        for (int c = 0; c < sizes_[b]; ++c, ++col) {
          lin += a_[k * total_ + col] * p[b][c];
          arg += b_[k * total_ + col] * p[b][c];
        }
      }
      r[k] = lin + 0.1 * std::sin(arg);
      if (j == nullptr) continue;
      const double d = 0.1 * std::cos(arg);
      col = 0;
      for (size_t b = 0; b < sizes_.size(); ++b) {
        for (int c = 0; c < sizes_[b]; ++c, ++col) {
          if (j[b] != nullptr)
            j[b][k * sizes_[b] + c] = a_[k * total_ + col] + d * b_[k * total_ + col];
        }
      }
    }
    return true;
  }
  const char* name() const override { return "stand_in"; }

 private:
  std::vector<int> sizes_;
  int nr_;
  int total_ = 0;
  std::vector<double> a_, b_, c_;
};

struct TebShapedProblem {
  int agents = 1;
  int poses = 60;
  std::vector<double> pose_values;  // agents * poses * 3
  std::vector<double> dt_values;    // poses - 1
  std::vector<std::unique_ptr<SmoothStandInTerm>> terms;
  Problem problem;

  // human_human_pairs: every pair of humans at every pose (what the issue asks for by
  // default; it makes every time slice a clique), or none (a provider that gates the
  // human-human terms by distance sees few pairs).
  // human_poses: length of the human bands (the first human_poses grid poses; 0 = the whole
  // grid). The standard problem has human bands over a 5 s prediction: 17 poses at
  // dt 0.3 s, against ~60 for the robot.
  TebShapedProblem(int humans, int num_poses, bool human_human_pairs = true, int human_poses = 0,
                   unsigned seed = 42)
      : agents(1 + humans), poses(num_poses) {
    const int hp = human_poses > 0 ? std::min(human_poses, num_poses) : num_poses;
    auto length = [&](int a) { return a == 0 ? poses : hp; };
    std::mt19937 rng(seed);
    pose_values.assign(static_cast<size_t>(agents) * poses * 3, 0.0);
    dt_values.assign(poses - 1, 0.3);
    Reset();
    std::vector<int> dt(poses - 1);
    for (int i = 0; i + 1 < poses; ++i) dt[i] = problem.AddTimeBlock(&dt_values[i], {-1, i}, 0.01);
    std::vector<std::vector<int>> pose(agents, std::vector<int>(poses));
    for (int a = 0; a < agents; ++a) {
      for (int i = 0; i < length(a); ++i) {
        pose[a][i] = problem.AddPoseBlock(&pose_values[(a * poses + i) * 3], {a, i});
      }
      problem.SetFixed(pose[a][0], true);  // measured start poses
    }
    auto add = [&](std::vector<int> blocks, int nr, double weight) {
      std::vector<int> sizes;
      for (int b : blocks) sizes.push_back(problem.block(b).size);
      terms.push_back(std::make_unique<SmoothStandInTerm>(sizes, nr, rng));
      problem.AddTerm(terms.back().get(), weight, std::span<const int>(blocks));
    };
    for (int a = 0; a < agents; ++a) {
      const int m = length(a);
      for (int i = 0; i < m; ++i) {
        add({pose[a][i]}, 2, 1.0);               // via-point
        if (a == 0) add({pose[a][i]}, 1, 10.0);  // obstacle (a few per pose in reality)
        if (i + 1 < m) {
          add({pose[a][i], pose[a][i + 1], dt[i]}, 2, 1.0);  // velocity
          add({pose[a][i], pose[a][i + 1]}, 1, 100.0);       // kinematics
        }
        if (i + 2 < m) add({pose[a][i], pose[a][i + 1], pose[a][i + 2], dt[i], dt[i + 1]}, 2, 1.0);
      }
    }
    for (int i = 0; i + 1 < poses; ++i) add({dt[i]}, 1, 1.0);  // time optimal
    for (int h = 1; h < agents; ++h) {
      for (int i = 0; i < hp; ++i) {
        add({pose[0][i], pose[h][i]}, 1, 20.0);  // human-robot safety
        if (i + 1 < hp) {
          add({pose[0][i], pose[0][i + 1], pose[h][i], pose[h][i + 1], dt[i]}, 2,
              20.0);  // ttc, dir
        }
        if (!human_human_pairs) continue;
        for (int k = h + 1; k < agents; ++k) add({pose[h][i], pose[k][i]}, 1, 20.0);  // h-h safety
      }
    }
  }

  // Straight-line initial bands (the start of every benchmark iteration).
  void Reset() {
    for (int a = 0; a < agents; ++a) {
      for (int i = 0; i < poses; ++i) {
        double* p = &pose_values[(a * poses + i) * 3];
        p[0] = 0.2 * i * (a == 0 ? 1.0 : -1.0);
        p[1] = 0.3 * a;
        p[2] = a == 0 ? 0.0 : M_PI;
      }
    }
    for (double& dt : dt_values) dt = 0.3;
  }
};

}  // namespace coopnav::planner::bench
