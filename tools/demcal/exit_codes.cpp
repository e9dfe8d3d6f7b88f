#include "exit_codes.hpp"

#include <stdexcept>

#include "demcal/refsolver/errors.hpp"

namespace demcal::cli {

int exit_code_for(const std::exception& e) {
  if (dynamic_cast<const refsolver::InstabilityError*>(&e)) return exit_unstable;
  if (dynamic_cast<const refsolver::BuildError*>(&e)) return exit_bad_input;
  if (dynamic_cast<const std::invalid_argument*>(&e)) return exit_bad_input;
  return exit_internal;
}

}  // namespace demcal::cli
