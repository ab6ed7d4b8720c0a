#pragma once
// log(sum_i exp(x_i)) without overflow: the largest term factored out.
// -infinity for an empty list or when every term is -infinity.

#include <span>

namespace infosched {

double log_sum_exp(std::span<const double> terms);

}  // namespace infosched
