#pragma once
// A case that sets only the keys the schema requires, every other key at its schema default:
// where code builds a solver without a case file (tests), its numbers still come from the schema.
#include "params/case_input.hpp"

namespace sph {

// resolution.h = h and time.end = t_end; the domain unbounded (+-1e30 m); no [[section]] entries.
CaseInput default_case(const Schema& schema, int dim, double h, double t_end);

}  // namespace sph
