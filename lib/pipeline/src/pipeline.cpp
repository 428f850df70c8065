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

Solved run_solve(const spec::SourceText& source, const Deadline& deadline, bool controller) {
  // 1-4. as above.
  pfaffian::Pfaffian p = run_pdes(source);
  // 5. First integrals, particular solution, verification by substitution.
  solution::Solution s = solution::solve(p, deadline);
  // 6. H_d and the feedback law with Phi symbolic; the closed loop checked.
  if (!controller) return {std::move(s), std::nullopt};
  auto c = control::build_controller(s, deadline);
  // 7. A family of M_d (one free constant): when x* cannot be made a strict minimum with the
  //    first admissible constant, the next ones are tried; the first that works is kept.
  auto unassigned = [](const solution::Solution& s, const std::optional<control::Controller>& c) {
    return s.kinetic && s.kinetic->solution && c && !c->chosen && c->equilibrium.given;
  };
  for (std::size_t skip = 1; unassigned(s, c) && s.kinetic->more_choices && skip < 8; ++skip) {
    solution::Solution next = solution::solve(p, deadline, {skip});
    if (!next.kinetic || !next.kinetic->solution) break;
    auto cn = control::build_controller(next, deadline);
    if (cn && cn->chosen) return {std::move(next), std::move(cn)};
    if (!next.kinetic->more_choices) break;
  }
  return {std::move(s), std::move(c)};
}

}  // namespace idapbc::pipeline
