// Emitters: the result of a stage as text, JSON (SPEC.md) or LaTeX.
#pragma once

#include <ginac/ginac.h>

#include <nlohmann/json.hpp>
#include <string>

#include "idapbc/core/status.hpp"
#include "idapbc/pfaffian/pfaffian.hpp"
#include "idapbc/control/control.hpp"
#include "idapbc/simulate/simulate.hpp"
#include "idapbc/solution/solution.hpp"

namespace idapbc::emit {

// An expression in the spec's input syntax (GiNaC's default printing).
std::string to_string(const GiNaC::ex& e);
// An expression in LaTeX.
std::string to_latex(const GiNaC::ex& e);

// sum_i P_i D_i written coefficient first, D_i the printed derivatives;
// `latex` selects the printer. Zero coefficients are left out.
std::string linear_form(const std::vector<GiNaC::ex>& coefficients,
                        const std::vector<std::string>& derivatives, bool latex);

nlohmann::json pdes_json(const pfaffian::Pfaffian& p);
std::string pdes_text(const pfaffian::Pfaffian& p);
// An align environment; `standalone` wraps it in a document pdflatex compiles.
std::string pdes_latex(const pfaffian::Pfaffian& p, bool standalone);

// The solve stage (SPEC.md: solutions, status, obstruction, timing_ms).
// `limit`: the stage that reached the time limit (time_limit_reached), if any.
nlohmann::json solution_json(const solution::Solution& s,
                             const std::optional<control::Controller>& c = std::nullopt,
                             Stage limit = Stage::none);

// The simulation's summary (SPEC.md: simulation), and as text.
nlohmann::json simulation_json(const simulate::Simulation& s);
std::string simulation_text(const simulate::Simulation& s);
std::string solution_text(const solution::Solution& s,
                          const std::optional<control::Controller>& c = std::nullopt,
                          Stage limit = Stage::none);
// Invariants, particular and general solution; with a controller also Phi,
// H_d and u (the chosen law, else the general one with Phi free).
std::string solution_latex(const solution::Solution& s, bool standalone,
                           const std::optional<control::Controller>& c = std::nullopt);

// `idapbc report`: one standalone document with the system, the matching PDEs, their Pfaffian
// systems and the combinations used (with their curl test values), the solution, H_d and u,
// the equilibrium's certificate, and (with `sim`) the simulation's figure.
std::string report_latex(const solution::Solution& s, const std::optional<control::Controller>& c,
                         const simulate::Simulation* sim);

}  // namespace idapbc::emit
