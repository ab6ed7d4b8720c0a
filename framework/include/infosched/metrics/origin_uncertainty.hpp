#pragma once
// The information a detection carries when it may be a false alarm, as a
// fraction of the clutter-free H' R^-1 H (the information reduction factor
// for measurement origin uncertainty; Niu, Willett & Bar-Shalom 2001).
//
// The tracker's model of one receiver: measurements arrive as a Poisson
// process of intensity  lambda_FA / V  (false alarms, uniform over the
// measurement space of volume V)  +  r P_D N(z; h(x), R)  (the emitter,
// pulsing at rate r). Its Fisher information about h(x), per expected
// detection and in whitened coordinates u = R^-1/2 (z - h(x)), is q I with
//   q(c, d) = (1/d) * integral over R^d of |u|^2 phi(u)^2 / (phi(u) + c) du,
//   c = lambda_FA sqrt(det R) / (V r P_D),
// phi the standard normal density in d dimensions. q(0, d) = 1 and q falls
// towards 0 as false alarms crowd the emitter's own measurements.

namespace infosched {

// q(c, d) above, for c >= 0 and d >= 1, to about 1e-9 (Simpson's rule on
// the radial integral).
double detection_information_fraction(double clutter_ratio, int dimension);

}  // namespace infosched
