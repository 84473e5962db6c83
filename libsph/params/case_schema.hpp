#pragma once
// The declaration of every case-file section and parameter (one place; see parameter.hpp).
#include "params/parameter.hpp"

namespace sph {

const Schema& case_schema();

}  // namespace sph
