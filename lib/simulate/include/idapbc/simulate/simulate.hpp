// The simulation stage: the closed loop integrated from a perturbation of
// x* with an adaptive Runge-Kutta method (Boost.Odeint's Dormand-Prince
// 5(4) with dense output), the plant's own equations driven by the
// computed feedback law:
//   PCH:        dx/dt = (J - R) grad H + g u(x)
//   mechanical: dq/dt = M^-1 p,  dp/dt = -grad_q H + G u(q, p)
// evaluated at the spec's parameter values, and H_d along the way.
#pragma once

#include <string>
#include <vector>

#include "idapbc/control/control.hpp"
#include "idapbc/core/deadline.hpp"

namespace idapbc::simulate {

// Where the simulation starts: x* perturbed (the default), a given x0, or the boundary point of
// the region-of-attraction estimate (control::Region), which the caller puts in x0.
enum class Start { perturbation, given, region_boundary };

struct Options {
  double t_end = 300;
  std::vector<double> x0;      // empty: x* perturbed (see README)
  Start start = Start::perturbation;  // what x0 is (reported); x0 empty: perturbation
  std::size_t samples = 2000;  // rows of the trajectory
  double abs_tol = 1e-10, rel_tol = 1e-8;
  std::size_t max_evaluations = 5000000;
};

struct Simulation {
  std::vector<std::string> columns;        // t, states, H_d, inputs
  std::vector<std::vector<double>> rows;   // one per sample
  std::vector<double> x0, x_star;
  Start start = Start::perturbation;
  double t_end = 0, t_reached = 0;
  std::size_t evaluations = 0;
  double initial_distance = 0, final_distance = 0;
  double H_d_initial = 0, H_d_final = 0;
  bool H_d_decreasing = false;  // non-increasing at every sample (to rounding)
  bool converged = false;       // final distance < 1e-2 of the initial one
  std::string status;           // completed, diverged, too_many_steps
  std::string reason;
};

// Needs Controller::chosen and a value for every parameter (else UserError).
Simulation simulate(const solution::Solution& s, const control::Controller& c, const Options& o,
                    const Deadline& deadline);

std::string csv(const Simulation& s);
// The figure of a simulation (figure.cpp): one panel per state (x* dashed), then H_d and each
// input, with axes, ticks and a grid, over the transient (up to 1.5 times the time after which
// the distance to x* stays below 1% of the initial one, the whole run if it never does).
// As a standalone SVG image, and as a LaTeX picture (no package needed) for the report.
std::string svg(const Simulation& s, const std::string& title);
std::string latex_figure(const Simulation& s, const std::vector<std::string>& tex_columns);
// The time span the figure shows.
double shown_span(const Simulation& s);

}  // namespace idapbc::simulate
