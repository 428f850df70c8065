// Which exceptions are the computer algebra giving up (see gave_up.hpp).
#include "idapbc/expr/gave_up.hpp"

#include <stdexcept>

#include "idapbc/core/error.hpp"

namespace idapbc::expr {

bool is_cas_give_up(const std::exception& e) noexcept {
  if (dynamic_cast<const InternalError*>(&e) || dynamic_cast<const UserError*>(&e)) return false;
  return dynamic_cast<const std::runtime_error*>(&e) || dynamic_cast<const std::logic_error*>(&e);
}

}  // namespace idapbc::expr
