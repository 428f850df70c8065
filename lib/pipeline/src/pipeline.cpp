// The pipeline as a straight list of calls; each stage is a pure function
// of the previous stage's result.
#include "idapbc/pipeline/pipeline.hpp"

namespace idapbc::pipeline {

pfaffian::Pfaffian run_pdes(const spec::SourceText& source) {
  // 1. Read the spec: structure, names, expressions with their locations.
  spec::Spec s = spec::read_spec(source);
  // 2. Check it into a model: shapes, skew/symmetric, PSD, ranks.
  model::Model m = model::build_model(s);
  // 3. Derive the matching PDEs (g_perp computed symbolically).
  matching::Matching pdes = matching::derive_matching(m);
  // 4. Write each PDE as its characteristic (Pfaffian) system.
  return pfaffian::derive_pfaffian(pdes);
}

namespace {

// Which stage reached the time limit: the kinetic-energy matching (mechanical specs with
// M_d unknown), the PDE solution, or the controller.
Stage limit_of(const solution::Solution& s, const std::optional<control::Controller>& c) {
  if (s.timed_out()) {
    return s.kinetic && s.kinetic->timed_out ? Stage::kinetic : Stage::solve;
  }
  return c && c->timed_out ? Stage::controller : Stage::none;
}

// The result: with M_d's family constant chosen by the controller, the solution at that
// constant (the controller's instance), else the solution as solved.
Solved finished(solution::Solution s, std::optional<control::Controller> c) {
  if (c && c->solution) {
    s = std::move(*c->solution);
    c->solution.reset();
  }
  Stage limit = limit_of(s, c);
  return {std::move(s), std::move(c), limit};
}

}  // namespace

bool Solved::complete(bool controller_stage) const {
  if (limit != Stage::none || solution.status() != Status::solved) return false;
  if (!controller_stage || solution.pfaffian.matching.model.equilibrium.empty()) return true;
  return controller && controller->chosen.has_value();
}

Solved run_solve(const spec::SourceText& source, const Deadline& deadline, bool controller, Stage expire_at) {
  auto deadline_of = [&](std::initializer_list<Stage> stages) {
    for (Stage st : stages)
      if (st == expire_at) return Deadline::passed();
    return deadline;
  };
  // 1-4. as above.
  pfaffian::Pfaffian p = run_pdes(source);
  // 5. First integrals, particular solution, verification by substitution. Mechanical specs
  //    with M_d unknown in two steps: 5a. the kinetic-energy matching solved for M_d's unknown
  //    (J_2 eliminated; a one-constant family kept symbolic); 5b. M_d and J_2, and the
  //    potential-energy PDE with that M_d.
  const model::Model& m = p.matching.model;
  solution::Solution s =
      m.spec.kind == spec::Kind::mechanical && m.kinetic_shaping
          ? solution::solve_potential(solution::solve_kinetic(p, deadline_of({Stage::kinetic})),
                                      deadline_of({Stage::solve}))
          : solution::solve(p, deadline_of({Stage::kinetic, Stage::solve}));
  // 6. H_d and the feedback law, Phi and (for a family of M_d) its constant chosen so that x*
  //    is a certified strict minimum; the closed loop checked.
  if (!controller) return finished(std::move(s), std::nullopt);
  auto c = control::build_controller(s, deadline_of({Stage::controller}));
  return finished(std::move(s), std::move(c));
}

}  // namespace idapbc::pipeline
