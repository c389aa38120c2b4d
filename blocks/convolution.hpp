// Convolution integration of linear first- and second-order systems (report
// appendix D; listing subroutines PQ1 and CONVO1). Pure math, no engine types.
//
// A system written with its forcing function in the highest derivative,
//   first order   x' + W x = u                  (1/(s+W))
//   second order  x'' + D x' + E x = u          (1/(s^2+Ds+E))
// is advanced exactly over a step h for an input reconstructed by three Taylor
// terms u, u', u'' at t_k (equation D6):
//   x(t_k+h) = P(h) x(t_k) + q1 u + q2 u' + q3 u''.
// Output equations (tables DI, DII) add the numerator dynamics.
#pragma once

#include <array>
#include <string>

namespace arfds::conv {

// ---------------------------------------------------------------- first order
// PQ1 (listing PQ1 000002-000035): P = e^{-Wh}, q1 = (1-P)/W, q2 = (h-q1)/W,
// q3 = (h^2/2 - q2)/W. For |W h| < 0.1 the same quantities come from their
// Taylor series q_i = sum_k (-W)^k h^{k+i}/(k+i)!, which avoids the
// cancellation of the recursion (and allows W = 0, a pure integrator).
struct FirstOrderPQ {
  double W = 0.0;  // negative of the root, 1/s
  double h = 0.0;  // step, s
  double P = 1.0;
  double q1 = 0.0, q2 = 0.0, q3 = 0.0;
};
FirstOrderPQ pq1(double W_per_s, double h_s);

// CONVO1 state update for one equation, NTERM = 1, 2 or 3 Taylor terms. The sum
// is formed in the listing's order ((q3 u'' + q2 u') + q1 u) + P x.
inline double convo1(const FirstOrderPQ& c, int nterm, double x, double u, double ud,
                     double udd) {
  double s = 0.0;
  if (nterm >= 3) s = c.q3 * udd;
  if (nterm >= 2) s = s + c.q2 * ud;
  s = s + c.q1 * u;
  return s + c.P * x;
}

// Input reconstruction over a step (appendix D, cases a, b, c): which value of
// u enters as the constant term.
enum class Reconstruction { Start, End, Average };  // (a) u(t_k), (b) u(t_k+h), (c) mean
Reconstruction parse_reconstruction(const std::string& s);  // "a"|"b"|"c"; throws
inline double reconstructed_input(Reconstruction r, double u_start, double u_end) {
  switch (r) {
    case Reconstruction::Start: return u_start;
    case Reconstruction::End: return u_end;
    case Reconstruction::Average: return 0.5 * (u_start + u_end);
  }
  return u_start;
}

// Table DI output equations, at t_k+h, from x1 and the input at that time.
enum class FirstOrderForm { Unit, Gain, GainS, GainLead };  // 1/(s+W) K/(s+W) Ks/(s+W) K(As+B)/(s+W)
FirstOrderForm parse_first_order_form(const std::string& s);  // throws std::invalid_argument
struct FirstOrderOutputCoeffs {
  double K = 1.0, A = 0.0, B = 1.0;
};
// x2 = dx/dt = u - W x1 (the table's "first derivative").
inline double first_order_xdot(double W, double x1, double u) { return u - W * x1; }
inline double first_order_output(FirstOrderForm f, const FirstOrderOutputCoeffs& k, double W,
                                 double x1, double u) {
  switch (f) {
    case FirstOrderForm::Unit: return x1;
    case FirstOrderForm::Gain: return k.K * x1;
    case FirstOrderForm::GainS: return k.K * (u - W * x1);
    case FirstOrderForm::GainLead: return k.K * ((k.B - k.A * W) * x1 + k.A * u);
  }
  return x1;
}

// --------------------------------------------------------------- second order
// x1 = x, x2 = x'. P = e^{Ah} with A = [[0,1],[-E,-D]]; q_i = [q_i1, q_i2]
// (appendix D; the report's q11 q12 q13 / q21 q22 q23 are q[0][0..2] / q[1][0..2]).
// The root type picks the closed form of the impulse response g(h), g'(h):
//   complex  (D^2 < 4E):  g = e^{-sh} sin(wh)/w
//   equal    (D^2 = 4E):  g = h e^{-sh}
//   unequal  (D^2 > 4E):  g = (e^{l1 h} - e^{l2 h})/(l1 - l2)
// and P = [[g' + D g, g], [-E g, g']]. The q's are the responses to u = 1, t,
// t^2/2 from rest: S1 = (1 - g' - D g)/E, S2 = (h - g - D S1)/E,
// S3 = (h^2/2 - S1 - D S2)/E; q_i = [S_i, S_{i-1}] with S_0 = g. For small
// step-scaled coefficients a power series replaces the divisions by E.
enum class RootType { Complex, RealEqual, RealUnequal };
struct SecondOrderPQ {
  double D = 0.0, E = 0.0, h = 0.0;
  RootType roots = RootType::Complex;
  double p11 = 1, p12 = 0, p21 = 0, p22 = 1;
  double q[2][3] = {{0, 0, 0}, {0, 0, 0}};  // q[row][term]
};
SecondOrderPQ pq2(double D_per_s, double E_per_s2, double h_s);

struct Vec2 {
  double x1 = 0.0, x2 = 0.0;
};
inline Vec2 convo2(const SecondOrderPQ& c, int nterm, Vec2 x, double u, double ud,
                   double udd) {
  double s1 = 0.0, s2 = 0.0;
  if (nterm >= 3) {
    s1 = c.q[0][2] * udd;
    s2 = c.q[1][2] * udd;
  }
  if (nterm >= 2) {
    s1 = s1 + c.q[0][1] * ud;
    s2 = s2 + c.q[1][1] * ud;
  }
  s1 = s1 + c.q[0][0] * u;
  s2 = s2 + c.q[1][0] * u;
  return {s1 + (c.p11 * x.x1 + c.p12 * x.x2), s2 + (c.p21 * x.x1 + c.p22 * x.x2)};
}
// x3 = x'' = u - D x2 - E x1.
inline double second_order_x3(double D, double E, Vec2 x, double u) {
  return u - D * x.x2 - E * x.x1;
}

// Table DII forms: 1/(.), K/(.), Ks/(.), Ks^2/(.), K(s+A)/(.), K(As^2+Bs+C)/(.)
enum class SecondOrderForm { Unit, Gain, GainS, GainS2, GainLead, GainQuadratic };
SecondOrderForm parse_second_order_form(const std::string& s);  // throws
struct SecondOrderOutputCoeffs {
  double K = 1.0, A = 0.0, B = 0.0, C = 0.0;
};
inline double second_order_output(SecondOrderForm f, const SecondOrderOutputCoeffs& k, double D,
                                  double E, Vec2 x, double u) {
  switch (f) {
    case SecondOrderForm::Unit: return x.x1;
    case SecondOrderForm::Gain: return k.K * x.x1;
    case SecondOrderForm::GainS: return k.K * x.x2;
    case SecondOrderForm::GainS2: return k.K * second_order_x3(D, E, x, u);
    case SecondOrderForm::GainLead: return k.K * (k.A * x.x1 + x.x2);
    case SecondOrderForm::GainQuadratic:
      return k.K * (k.A * u + (k.B - k.A * D) * x.x2 + (k.C - k.A * E) * x.x1);
  }
  return x.x1;
}

}  // namespace arfds::conv
