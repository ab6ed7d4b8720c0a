#include "infosched/math/spd.hpp"

#include <string>

namespace infosched::detail {

void throw_not_pd(std::string_view what, std::string_view reason) {
  throw NotPositiveDefiniteError(std::string(what) + ": " + std::string(reason));
}

}  // namespace infosched::detail
