// Splits a rational transfer function num(s)/den(s) into a direct term plus
// first- and second-order sections in parallel, as appendix D prescribes for
// third- and higher-order systems ("break them down by partial fractions into
// first- and second-order systems and then solve ... by parallel programming").
// Roots are the eigenvalues of the companion matrix of den (Eigen).
#pragma once

#include <vector>

namespace arfds::conv {

struct FirstOrderSection {  // K/(s+W)
  double W, K;
};
struct SecondOrderSection {  // (b1 s + b0)/(s^2 + D s + E): a complex pair or a real double root
  double D, E, b1, b0;
};
struct PartialFractions {
  double direct = 0.0;  // feedthrough (deg num == deg den)
  std::vector<FirstOrderSection> first;
  std::vector<SecondOrderSection> second;
};

// num, den in descending powers of s. Throws std::invalid_argument when den is
// zero, num has higher degree than den, or den has a repeated root (roots closer
// than 1e-4 relative) other than a real double root: a real double root becomes
// one second-order section with equal roots; higher multiplicities and repeated
// complex pairs are refused.
PartialFractions split_transfer_function(std::vector<double> num, std::vector<double> den);

}  // namespace arfds::conv
